#include "idl/transport/Topics.hpp"

namespace velos::transport {

namespace fdds = eprosima::fastdds::dds;

namespace {

template <typename Qos>
void apply(const TopicQos& t, Qos& q) {
  q.reliability().kind = t.reliability == Reliability::Reliable ? fdds::RELIABLE_RELIABILITY_QOS
                                                                : fdds::BEST_EFFORT_RELIABILITY_QOS;
  q.durability().kind = t.durability == Durability::TransientLocal ? fdds::TRANSIENT_LOCAL_DURABILITY_QOS
                                                                   : fdds::VOLATILE_DURABILITY_QOS;
  q.history().kind = t.keep_all ? fdds::KEEP_ALL_HISTORY_QOS : fdds::KEEP_LAST_HISTORY_QOS;
  q.history().depth = t.depth;
  q.resource_limits().max_instances = t.instances;
  q.resource_limits().max_samples_per_instance = t.depth;
  q.resource_limits().max_samples = t.instances * t.depth;
  // No data sharing: Fast DDS turns it on by itself for bounded types (ShipState) between
  // processes of one host, whatever the transport, and a reader then locks a mutex in the
  // writer's shared segment. A writer killed while holding it (a server's SIGKILL) makes the
  // reader's next lock throw an uncaught boost::interprocess exception, which ends the client
  // (seen under AddressSanitizer in ResumeSession). Our transports carry the data instead.
  q.data_sharing().off();
}

}  // namespace

fdds::DataWriterQos writer_qos(const TopicQos& t) {
  fdds::DataWriterQos q = fdds::DATAWRITER_QOS_DEFAULT;
  apply(t, q);
  // A full keep-all history blocks write() for at most this long, then the write fails (and is
  // counted): a stalled recorder must not stall the simulation.
  q.reliability().max_blocking_time = eprosima::fastrtps::Duration_t(0, 20'000'000);
  // Readers acknowledge when the writer sends a heartbeat: by default every 3 s (or per segment of
  // data), longer than a 30 Hz recorder's buffer of 32 ticks lasts. Every 100 ms keeps it drained
  // (velos-session-bench: 240 of 240 ticks whole instead of about half).
  if (t.reliability == Reliability::Reliable)
    q.reliable_writer_qos().times.heartbeatPeriod = eprosima::fastrtps::Duration_t(0, 100'000'000);
  if (t.preallocated) {
    // Payloads of the type's bound, grown only for a sample larger than that.
    q.endpoint().history_memory_policy = eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
    q.resource_limits().allocated_samples = t.instances * t.depth;
  }
  return q;
}

fdds::DataReaderQos reader_qos(const TopicQos& t) {
  fdds::DataReaderQos q = fdds::DATAREADER_QOS_DEFAULT;
  apply(t, q);
  return q;
}

}  // namespace velos::transport
