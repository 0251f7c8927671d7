// The Fast DDS backend's account of DDS Security authentication (SecurityListener): a
// participant discovered and neither authorized nor refused is listed as unauthenticated, so
// that a stalled handshake is named at the start-up timeout (docs/deploy.md, "What the trace
// showed"). The listener is driven here with the events Fast DDS reports, in both orders.

#include <fastdds/rtps/builtin/data/ParticipantProxyData.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "fastdds/core.h"

namespace imp::transport::fastdds_backend {
namespace {

namespace rtps = eprosima::fastrtps::rtps;

rtps::GUID_t Guid(std::uint8_t last) {
  rtps::GUID_t g;
  g.guidPrefix.value[11] = last;
  g.entityId = rtps::c_EntityId_RTPSParticipant;
  return g;
}

void Discovery(SecurityListener& l, std::uint8_t id, const std::string& name,
               rtps::ParticipantDiscoveryInfo::DISCOVERY_STATUS status) {
  rtps::ParticipantProxyData data{rtps::RTPSParticipantAllocationAttributes()};
  data.m_guid = Guid(id);
  data.m_participantName = name;
  rtps::ParticipantDiscoveryInfo info(data);
  info.status = status;
  l.on_participant_discovery(nullptr, std::move(info));
}

void Authentication(SecurityListener& l, std::uint8_t id,
                    rtps::ParticipantAuthenticationInfo::AUTHENTICATION_STATUS status) {
  rtps::ParticipantAuthenticationInfo info;
  info.guid = Guid(id);
  info.status = status;
  l.onParticipantAuthentication(nullptr, std::move(info));
}

using D = rtps::ParticipantDiscoveryInfo;
using A = rtps::ParticipantAuthenticationInfo;

TEST(SecurityListener, ADiscoveredParticipantIsUnauthenticatedUntilAuthorizedOrRefused) {
  SecurityListener l("listener_test", true, false);
  Discovery(l, 1, "plant", D::DISCOVERED_PARTICIPANT);
  Discovery(l, 2, "joint_io", D::DISCOVERED_PARTICIPANT);
  Discovery(l, 3, "imp_run", D::DISCOVERED_PARTICIPANT);
  EXPECT_EQ(l.Unauthenticated().size(), 3u);
  Authentication(l, 1, A::AUTHORIZED_PARTICIPANT);
  Authentication(l, 3, A::UNAUTHORIZED_PARTICIPANT);  // refused: settled, not stalled
  EXPECT_EQ(l.Unauthenticated(), std::vector<std::string>{"joint_io"});
  Discovery(l, 2, "joint_io", D::DROPPED_PARTICIPANT);  // gone: nothing to wait for
  EXPECT_TRUE(l.Unauthenticated().empty());
}

TEST(SecurityListener, AnAuthorizationBeforeItsDiscoveryLeavesNothingListed) {
  SecurityListener l("listener_test", true, false);
  Authentication(l, 4, A::AUTHORIZED_PARTICIPANT);
  Discovery(l, 4, "trajectory_generator", D::DISCOVERED_PARTICIPANT);
  EXPECT_TRUE(l.Unauthenticated().empty());
  // Found again after it left: a fresh handshake, listed until it ends.
  Discovery(l, 4, "trajectory_generator", D::REMOVED_PARTICIPANT);
  Discovery(l, 4, "trajectory_generator", D::DISCOVERED_PARTICIPANT);
  EXPECT_EQ(l.Unauthenticated(), std::vector<std::string>{"trajectory_generator"});
}

TEST(SecurityListener, WithoutSecurityNothingIsEverListed) {
  SecurityListener l("listener_test", false, true);  // the trace only (IMP_DDS_TRACE)
  Discovery(l, 5, "plant", D::DISCOVERED_PARTICIPANT);
  EXPECT_TRUE(l.Unauthenticated().empty());
}

}  // namespace
}  // namespace imp::transport::fastdds_backend
