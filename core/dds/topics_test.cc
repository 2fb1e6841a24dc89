#include "core/dds/topics.h"

#include <cstdlib>
#include <gtest/gtest.h>
#include <set>

#include "core/dds/cdr.h"
#include "core/dds/domain.h"
#include "core/dds/type_support.h"

namespace plugtherm::dds {
namespace {

TEST(Topics, EachTypeHasItsOwnTopicAndTheNameFastddsgenRegisters) {
  std::set<std::string_view> names;
  int count = 0;
  ForEachMessage([&]<typename T>(std::type_identity<T>) {
    using Traits = TopicTraits<T>;
    typename detail::TypeSupportOf<T>::Type support;
    EXPECT_EQ(support.getName(), std::string(Traits::kType));
    EXPECT_EQ(std::string(Traits::kName), "plugtherm/" + std::string(Traits::kShortName));
    EXPECT_TRUE(names.insert(Traits::kName).second) << Traits::kName << " twice";
    ++count;
  });
  EXPECT_EQ(count, 8);
  // The pairings the programs rely on (DESIGN.md section 2).
  EXPECT_EQ(TopicTraits<msg::AgentStatus>::kQos, QosPreset::kLatched);
  EXPECT_EQ(TopicTraits<msg::ModelUpdate>::kQos, QosPreset::kLatched);
  EXPECT_EQ(TopicTraits<msg::Setpoint>::kQos, QosPreset::kCommand);
  EXPECT_EQ(TopicTraits<msg::Transition>::kQos, QosPreset::kTrainingData);
}

TEST(Topics, CdrRoundTripsAndShortBuffersAreRefused) {
  msg::Setpoint sp;
  sp.zone_id("zone0");
  sp.step(12);
  sp.setpoint_c(22.5);
  detail::TypeSupportOf<msg::Setpoint>::Type support;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(support.getSerializedSizeProvider(&sp)());
  ASSERT_TRUE(support.serialize(&sp, &payload));
  msg::Setpoint back;
  ASSERT_TRUE(FromCdr(payload.data, payload.length, back));
  EXPECT_EQ(back.zone_id(), "zone0");
  EXPECT_EQ(back.step(), 12);
  EXPECT_EQ(back.setpoint_c(), 22.5);
  EXPECT_FALSE(FromCdr(payload.data, 6, back));
}

TEST(Domain, OneRuleForEveryEntryPath) {
  EXPECT_TRUE(ValidateDomainId(0).ok());
  EXPECT_TRUE(ValidateDomainId(kMaxDomainId).ok());
  EXPECT_EQ(ValidateDomainId(233).message(), "dds: domain_id = 233 outside 0..232");
  EXPECT_FALSE(ValidateDomainId(-1).ok());
  setenv("PLUGTHERM_DOMAIN_ID", "233", 1);
  EXPECT_EQ(DomainFromEnvironment(7), 7);
  setenv("PLUGTHERM_DOMAIN_ID", "12x", 1);
  EXPECT_EQ(DomainFromEnvironment(7), 7);
  setenv("PLUGTHERM_DOMAIN_ID", "232", 1);
  EXPECT_EQ(DomainFromEnvironment(7), 232);
  unsetenv("PLUGTHERM_DOMAIN_ID");
  EXPECT_EQ(DomainFromEnvironment(7), 7);
}

}  // namespace
}  // namespace plugtherm::dds
