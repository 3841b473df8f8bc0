// Topic names (docs/design.md, "Topics, on the wire"). The loop topics carry sample sets keyed by
// writer and part (sample_set.h); the per-vehicle view is rebuilt by the readers.
#pragma once

namespace quad::dds::topics {

inline constexpr const char* kMeasurement = "measurement";  // plant -> observer, attitude, monitor
inline constexpr const char* kTruth = "truth";              // plant -> monitor only
inline constexpr const char* kEstimate = "estimate";        // observer -> position, monitor
inline constexpr const char* kAttitudeSetpoint =
    "attitude_setpoint";                              // position -> attitude, monitor
inline constexpr const char* kActuator = "actuator";  // attitude -> plant, observer, monitor
inline constexpr const char* kMission = "mission";    // launcher -> position, monitor
// Lock-step recording feeds (quad/runtime/record_feed.h): batches of the loop topics above.
inline constexpr const char* kRecordTruth = "record_truth";              // plant -> monitor only
inline constexpr const char* kRecordMeasurement = "record_measurement";  // plant -> monitor (MCAP)
inline constexpr const char* kRecordEstimate = "record_estimate";        // observer -> monitor
inline constexpr const char* kRecordAttitudeSetpoint =
    "record_attitude_setpoint";                                    // position -> monitor
inline constexpr const char* kRecordActuator = "record_actuator";  // attitude -> monitor
inline constexpr const char* kProcessReady = "process_ready";  // every process -> plants (start-up)
inline constexpr const char* kLinkReport = "link_report";      // every reading process -> monitor
inline constexpr const char* kFaults = "faults";               // launcher -> every process
inline constexpr const char* kFaultCommand = "fault_command";  // quadctl -> launcher
inline constexpr const char* kPlantStatus = "plant_status";    // plant -> monitor (failsafe)
inline constexpr const char* kRecorderProgress =
    "recorder_progress";  // recorder -> plant (lock-step)

}  // namespace quad::dds::topics
