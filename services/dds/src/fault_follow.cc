// Node::follow_faults: every process with loop inputs reads the launcher's `faults` table
// (Quad.idl FaultTable; RELIABLE, TRANSIENT_LOCAL, so a process that starts late or restarts
// gets the faults in force) and applies it to its FaultGate on arrival.
#include <spdlog/spdlog.h>

#include "QuadPubSubTypes.h"
#include "quad/dds/fault_codec.h"
#include "quad/dds/node.h"
#include "quad/dds/topics.h"

namespace quad::dds {
namespace {

class FaultTableListener : public fdds::DataReaderListener {
 public:
  explicit FaultTableListener(FaultGate* gate) : gate_(gate) {}
  void on_data_available(fdds::DataReader* r) override {
    quad_msgs::FaultTable t;
    fdds::SampleInfo info;
    while (r->take_next_sample(&t, &info) == 0) {
      if (!info.valid_data) continue;
      const std::vector<FaultRule> rules = from_msg(t);
      gate_->set_rules(rules, t.seed(), t.version());
      spdlog::info("faults (version {}, seed {}): {}", t.version(), t.seed(), describe(rules));
    }
  }

 private:
  FaultGate* gate_;
};

}  // namespace

void Node::follow_faults() {
  if (faults_reader_) return;
  auto l = std::make_shared<FaultTableListener>(faults_.get());
  faults_listener_ = l;
  fdds::Topic* t = topic_for<quad_msgs::FaultTablePubSubType>(topics::kFaults);
  faults_reader_ =
      participant_->reader(t, "config_reader", l.get(), 0.0, fdds::StatusMask::data_available());
}

}  // namespace quad::dds
