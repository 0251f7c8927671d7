#pragma once

// Typed Fast DDS writer and reader behind the type-erased WriterImpl / ReaderImpl interfaces.

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <memory>
#include <string>

#include "convert.h"
#include "core.h"
#include "imp/transport/detail/endpoint.h"
#include "listeners.h"
#include "qos.h"

namespace imp::transport::fastdds_backend {

/// Fast DDS DataWriter for value type V; converts every sample to the generated class.
template <class V>
class FastWriter final : public detail::WriterImpl {
 public:
  FastWriter(std::shared_ptr<FastCore> core, const std::string& topic,
             const contract::TopicQos& qos)
      : core_(std::move(core)), topic_(topic), listener_(board_) {
    auto* dds_topic = core_->GetTopic(topic, TypeSupport(new typename DdsTypes<V>::PubSub()));
    writer_ = core_->publisher()->create_datawriter(dds_topic, MakeWriterQos(qos), &listener_,
                                                    eprosima::fastdds::dds::StatusMask::all());
    if (writer_ == nullptr) throw TransportError("cannot create Fast DDS writer on " + topic);
  }

  ~FastWriter() override {
    // What was written reaches the readers that are still there (linger.h); a best-effort
    // writer returns at once.
    const auto ns = core_->linger().Remaining().count();
    writer_->wait_for_acknowledgments(
        eprosima::fastrtps::Duration_t(static_cast<std::int32_t>(ns / 1'000'000'000),
                                       static_cast<std::uint32_t>(ns % 1'000'000'000)));
    core_->publisher()->delete_datawriter(writer_);
  }

  void Write(const void* value) override {
    typename DdsTypes<V>::Data data;
    ToDds(*static_cast<const V*>(value), data);
    if (!writer_->write(&data)) throw TransportError("Fast DDS write failed on " + topic_);
  }

 private:
  using TypeSupport = eprosima::fastdds::dds::TypeSupport;

  std::shared_ptr<FastCore> core_;
  std::string topic_;
  WriterListener listener_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
};

/// Fast DDS DataReader for value type V; polled (TakeLatest) or pushing to a callback.
template <class V>
class FastReader final : public detail::ReaderImpl {
 public:
  FastReader(std::shared_ptr<FastCore> core, const std::string& topic,
             const contract::TopicQos& qos, detail::UntypedCallback on_data)
      : core_(std::move(core)),
        on_data_(std::move(on_data)),
        listener_(board_, [this](eprosima::fastdds::dds::DataReader* r) { Dispatch(r); }) {
    namespace dds = eprosima::fastdds::dds;
    auto* dds_topic = core_->GetTopic(topic, dds::TypeSupport(new typename DdsTypes<V>::PubSub()));
    dds::StatusMask mask = dds::StatusMask::all();
    if (!on_data_) mask >> dds::StatusMask::data_available();
    reader_ =
        core_->subscriber()->create_datareader(dds_topic, MakeReaderQos(qos), &listener_, mask);
    if (reader_ == nullptr) throw TransportError("cannot create Fast DDS reader on " + topic);
  }

  ~FastReader() override { core_->subscriber()->delete_datareader(reader_); }

  bool TakeLatest(void* out) override {
    bool any = false;
    ForEachSample(reader_, [&](const V& value, const SampleOrigin&) {
      *static_cast<V*>(out) = value;
      any = true;
    });
    return any;
  }

 private:
  template <class F>
  static void ForEachSample(eprosima::fastdds::dds::DataReader* reader, F&& f) {
    typename DdsTypes<V>::Data data;
    eprosima::fastdds::dds::SampleInfo info;
    while (reader->take_next_sample(&data, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      V value;
      FromDds(data, value);
      f(value, SampleOrigin{GuidOf(info.publication_handle)});
    }
  }

  void Dispatch(eprosima::fastdds::dds::DataReader* reader) {
    ForEachSample(reader,
                  [this](const V& value, const SampleOrigin& origin) { on_data_(&value, origin); });
  }

  std::shared_ptr<FastCore> core_;
  detail::UntypedCallback on_data_;
  ReaderListener listener_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
};

}  // namespace imp::transport::fastdds_backend
