// What a topic's QoS makes of the server's memory (docs/soak.md).
#include <gtest/gtest.h>

#include "idl/transport/Topics.hpp"

using namespace velos::transport;
namespace rtps = eprosima::fastrtps::rtps;

TEST(TopicQos, EventHistoryIsBoundedAndTakenAtTheStart) {
  const auto q = writer_qos(kEventsQos);
  EXPECT_EQ(q.history().kind, eprosima::fastdds::dds::KEEP_LAST_HISTORY_QOS);
  EXPECT_EQ(q.history().depth, kEventHistory);
  EXPECT_LE(kEventHistory, 1024) << "a late joiner's proxy in Fast DDS holds a list as long as the history";
  EXPECT_EQ(q.resource_limits().max_samples, kEventHistory);
  EXPECT_EQ(q.resource_limits().allocated_samples, kEventHistory);
  EXPECT_EQ(q.endpoint().history_memory_policy, rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE);
}

TEST(TopicQos, OtherWritersTakeMemoryAsSamplesCome) {
  // A reliable frame history preallocated would take 2,048 chunks of up to 56 KB at the start.
  const auto q = writer_qos(kRecorderQos);
  EXPECT_LT(q.resource_limits().allocated_samples, q.resource_limits().max_samples);
}

TEST(TopicQos, KeyedReadersHoldTheSameBoundOfClients) {
  // Fast DDS keeps a departed client's key until the table is full, then reuses an empty one.
  EXPECT_EQ(reader_qos(kHeartbeatQos).resource_limits().max_instances, kInputReaderQos.instances);
  EXPECT_EQ(reader_qos(kInputReaderQos).resource_limits().max_instances, 256);
}

// No topic shares a writer's memory with its readers (a killed writer would leave its lock held
// and end the readers' processes): every writer and reader has data sharing off.
TEST(TopicQos, NoDataSharingSoAKilledWriterCannotTakeItsReadersDown) {
  for (const TopicQos& t : {kSessionQos, kStreamQos, kEventsQos, kRecorderQos, kHeartbeatQos, kInputReaderQos, kInputWriterQos}) {
    EXPECT_EQ(writer_qos(t).data_sharing().kind(), eprosima::fastdds::dds::OFF);
    EXPECT_EQ(reader_qos(t).data_sharing().kind(), eprosima::fastdds::dds::OFF);
  }
}
