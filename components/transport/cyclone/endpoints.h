#pragma once

// Typed Cyclone DDS writer and reader behind the type-erased WriterImpl / ReaderImpl interfaces.

#include <dds/dds.h>

#include <memory>
#include <string>

#include "config.h"
#include "convert.h"
#include "core.h"
#include "imp/transport/detail/endpoint.h"
#include "listeners.h"

namespace imp::transport::cyclone_backend {

/// Cyclone data writer for value type V; converts every sample to the generated C struct.
template <class V>
class CycloneWriter final : public detail::WriterImpl {
 public:
  CycloneWriter(std::shared_ptr<CycloneCore> core, const std::string& topic,
                const contract::TopicQos& qos)
      : core_(std::move(core)), topic_(topic) {
    const dds_entity_t dds_topic = core_->GetTopic(topic, CTypes<V>::Descriptor());
    ListenerPtr listener = MakeWriterListener(&board_);
    writer_ = dds_create_writer(core_->participant(), dds_topic, MakeEndpointQos(qos).get(),
                                listener.get());
    if (writer_ < 0) {
      throw TransportError("cannot create Cyclone writer on " + topic + ": " +
                           dds_strretcode(writer_));
    }
  }

  // dds_delete itself lingers (up to Cyclone's WriterLingerDuration, 1 s) until the readers
  // still there have acknowledged what was written (linger.h: Fast DDS needs it asked).
  ~CycloneWriter() override { dds_delete(writer_); }

  void Write(const void* value) override {
    typename CTypes<V>::Data data{};
    ToC(*static_cast<const V*>(value), data);
    const dds_return_t rc = dds_write(writer_, &data);
    if (rc < 0)
      throw TransportError("Cyclone write failed on " + topic_ + ": " + dds_strretcode(rc));
  }

 private:
  std::shared_ptr<CycloneCore> core_;
  std::string topic_;
  dds_entity_t writer_ = 0;
};

/// Cyclone data reader for value type V; polled (TakeLatest) or pushing to a callback.
template <class V>
class CycloneReader final : public detail::ReaderImpl {
 public:
  CycloneReader(std::shared_ptr<CycloneCore> core, const std::string& topic,
                const contract::TopicQos& qos, detail::UntypedCallback on_data)
      : core_(std::move(core)), on_data_(std::move(on_data)) {
    const dds_entity_t dds_topic = core_->GetTopic(topic, CTypes<V>::Descriptor());
    ListenerPtr listener = MakeReaderListener(&board_, on_data_ ? &OnData : nullptr, this);
    reader_ = dds_create_reader(core_->participant(), dds_topic, MakeEndpointQos(qos).get(),
                                listener.get());
    if (reader_ < 0) {
      throw TransportError("cannot create Cyclone reader on " + topic + ": " +
                           dds_strretcode(reader_));
    }
  }

  // dds_delete waits for listener callbacks in progress, so `this` stays valid for them.
  ~CycloneReader() override { dds_delete(reader_); }

  bool TakeLatest(void* out) override {
    bool any = false;
    ForEachSample(reader_, nullptr, [&](const V& value, const SampleOrigin&) {
      *static_cast<V*>(out) = value;
      any = true;
    });
    return any;
  }

 private:
  // `writers`: where the writers' GUIDs are looked up (null: origins not wanted).
  template <class F>
  static void ForEachSample(dds_entity_t reader, WriterGuids* writers, F&& f) {
    typename CTypes<V>::Data data{};
    void* samples[1] = {&data};
    dds_sample_info_t info;
    while (dds_take(reader, samples, &info, 1, 1) > 0) {
      if (!info.valid_data) continue;
      V value;
      FromC(data, value);
      SampleOrigin origin;
      if (writers != nullptr) origin.writer = writers->Of(reader, info.publication_handle);
      f(value, origin);
    }
  }

  // Uses the reader handle passed in: the callback may run before dds_create_reader returns.
  static void OnData(dds_entity_t reader, void* arg) {
    auto* self = static_cast<CycloneReader*>(arg);
    ForEachSample(reader, &self->writers_, [self](const V& value, const SampleOrigin& origin) {
      self->on_data_(&value, origin);
    });
  }

  std::shared_ptr<CycloneCore> core_;
  detail::UntypedCallback on_data_;
  WriterGuids writers_;  // used by the listener thread only
  dds_entity_t reader_ = 0;
};

}  // namespace imp::transport::cyclone_backend
