<?xml version="1.0" encoding="UTF-8" ?>
<!--
  QoS of the quadrotor simulation, loaded by profile name (quad::dds::profile()):
    <mode>_<class>_<writer|reader>, mode lockstep or realtime, class loop or actuator;
    config_<writer|reader> for the mission and control topics;
    quad_participant for every process's single DomainParticipant.
  Lock-step loop topics: RELIABLE, TRANSIENT_LOCAL, KEEP_LAST 96 on writers, 64 on the loop's
    readers (which take at once). The loop never runs more than a step ahead of a reader in
    the loop. The recorder, outside it, reads batches of 32 steps of a group of 8 vehicles
    (lockstep_record_*, 16 deep per writer and group) and is kept within 96 steps by flow
    control (the plant waits for its recorder_progress reports), so it never falls out of a history (if it did, it would
    report the lost samples and fail: never a silent gap). TRANSIENT_LOCAL: a service that joins late gets what it missed.
    Depths stay small: Fast DDS 2.9's history operations are linear in the depth. (KEEP_ALL
    would hold the loop back by itself, but Fast DDS 2.9 then blocks: a durable KEEP_ALL
    history is never freed, and a volatile one frees only on heartbeats.)
  Real-time loop topics: BEST_EFFORT, KEEP_LAST 1, VOLATILE. Their deadline (per instance) is
    set by the code from the scenario: realtime.deadline_periods control periods.
  Real-time loop topics: MANUAL_BY_TOPIC liveliness with a 0.1 s lease, asserted by every
    write (500 or 250 per second), so a writer that stops (its process killed, frozen or
    stalled) is noticed within 0.1 s, per writer. Not AUTOMATIC: Fast DDS 2.9 ties a remote
    AUTOMATIC writer's liveliness to its participant's lease (2 s here), and a process frozen
    for 2 s was not reported at all (tests/integration/test_link_events.sh).
  Lock-step loop topics: no liveliness lease (Fast DDS's default, infinite), and writers'
    nackSupressionDuration 10 ms (default 0). Both for speed: Fast DDS 2.9 restarts a timer
    for every sample a reader with a finite lease receives (assert_writer_liveliness) and for
    every sample a writer sends with a zero suppression time, and every restart wakes the
    participant's event thread; that doubled the thread wake-ups per step (perf sched_wakeup
    call graphs, docs/performance.md). A lock-step process that dies still ends the
    run: the launcher sees the child exit. The cost of
    the 10 ms: a NACK for a sample less than 10 ms old is ignored (repairs over a lossy UDP link
    wait up to 10 ms; shared memory loses nothing).
  Lock-step writers: no piggybacked heartbeats, a periodic one every 100 ms instead. Fast DDS
    2.9 piggybacks a heartbeat on every sample once a KEEP_LAST history is full (always, after
    96 steps), and each makes the reader answer with an ACKNACK within 5 ms: a wake-up of the
    reader's event thread and one of the writer's process per pair every 5 ms. The 100 ms
    period also bounds how long a lost first handshake can hold a sample back.
  link_report (every reading process's link health, 5 Hz) and process_ready: config_*.
  actuator: exclusive ownership decided by its readers, not by DDS (SHARED here): the primary
    attitude controller's profile has strength 10, a hot standby's (quad_attitude with its
    standby flag; *_standby profiles) 5; the writer stamps its strength in every command and
    the plant and the observer follow the strongest writer heard within their liveliness
    lease, 0.1 s (quad/dds/owner_arbiter.h). With DDS EXCLUSIVE ownership, Fast DDS 2.9
    sometimes left a vehicle's instance with a SIGKILLed writer: for good after a restart of
    the primary, for 4 s with a standby. The real-time reader keeps 4 samples per vehicle
    (not 1): both writers' commands arrive, and the newest must not push out the owner's.
    The recording feed record_actuator is SHARED too (the recorder keeps the first command of
    a step it gets; with a standby running, it may be the standby's).
  max_instances 512 on every keyed topic (Fast DDS's default is 10). Data sharing off: samples
    go through the shared-memory or UDP transport.
  Shared memory: healthy_check_timeout_ms 100 (Fast DDS's default 1000). A process that sends
    to a peer's port for the first time checks that the port's listeners are alive, and when
    an idle listener has not woken since the last check it sleeps a third of this timeout
    (Fast DDS 2.9, upstream issue eProsima/Fast-DDS#6535), in the writing thread: 333 ms by
    default. In secured real-time runs such a first send came after the loop had started in
    5 of 8 runs and held the loop for 255 ms (the plant's loop latency p99), and 2 of them
    crashed; with 100 ms the hold is 33 ms at most (test_security_realtime). An idle listener
    wakes every third of it (33 ms) to show it is alive; a port whose listener cannot run for
    100 ms while a peer opens it is taken for dead.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <!-- Shared memory within a host (a 2 MiB segment: the 512 KiB default overflows during
           discovery bursts of a fleet; a role process enlarges it to 64 KiB per vehicle it
           serves, ParticipantOptions::shm_segment_min) and UDP across hosts. -->
      <transport_descriptor>
        <transport_id>quad_shm</transport_id>
        <type>SHM</type>
        <segment_size>2097152</segment_size>
        <!-- see the header: a first send to a port waits a third of this at most -->
        <healthy_check_timeout_ms>100</healthy_check_timeout_ms>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>quad_udp</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="quad_participant">
      <rtps>
        <userTransports>
          <transport_id>quad_shm</transport_id>
          <transport_id>quad_udp</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <discovery_config>
            <!-- Infinite: a participant is dropped when it says it leaves, never for silence.
                 Fast DDS 2.9 checks every remote participant's lease on a timer, and a check
                 that runs while that participant is being removed (it left) hits an assertion
                 in Debian's build (PDP.cpp:1140 check_remote_participant_liveliness: seen
                 when a process of a 33-process run finished beside the others). With an
                 infinite lease the timer never fires. A process that dies without leaving is
                 still seen: the launcher reaps it, the loop writers' 0.1 s liveliness
                 (real time) and the recorder's flow control (a silent monitor is dropped
                 after 3 s) do not depend on this lease. -->
            <leaseDuration><sec>DURATION_INFINITY</sec><nanosec>DURATION_INFINITY</nanosec></leaseDuration>
            <leaseAnnouncement><sec>0</sec><nanosec>500000000</nanosec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <!-- lock-step -->
    <data_writer profile_name="lockstep_loop_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>96</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>49152</max_samples>
          <max_instances>512</max_instances>
          <max_samples_per_instance>96</max_samples_per_instance>
          <allocated_samples>64</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>30</sec><nanosec>0</nanosec></max_blocking_time></reliability>
        <disable_heartbeat_piggyback>true</disable_heartbeat_piggyback>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <!-- see the header: one nack-suppression timer start per 10 ms, not per sample -->
      <times><heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod><nackSupressionDuration><sec>0</sec><nanosec>10000000</nanosec></nackSupressionDuration></times>
    </data_writer>
    <data_reader profile_name="lockstep_loop_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>64</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>32768</max_samples>
          <max_instances>512</max_instances>
          <max_samples_per_instance>64</max_samples_per_instance>
          <allocated_samples>64</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>
    <data_writer profile_name="lockstep_actuator_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>96</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>49152</max_samples>
          <max_instances>512</max_instances>
          <max_samples_per_instance>96</max_samples_per_instance>
          <allocated_samples>64</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>30</sec><nanosec>0</nanosec></max_blocking_time></reliability>
        <disable_heartbeat_piggyback>true</disable_heartbeat_piggyback>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <ownership><kind>SHARED</kind></ownership>
        <ownershipStrength><value>10</value></ownershipStrength>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <!-- see the header: one nack-suppression timer start per 10 ms, not per sample -->
      <times><heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod><nackSupressionDuration><sec>0</sec><nanosec>10000000</nanosec></nackSupressionDuration></times>
    </data_writer>
    <data_reader profile_name="lockstep_actuator_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>64</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>32768</max_samples>
          <max_instances>512</max_instances>
          <max_samples_per_instance>64</max_samples_per_instance>
          <allocated_samples>64</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <ownership><kind>SHARED</kind></ownership>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>
    <!-- the recorder: outside the loop, so it may lag; a deep reader history absorbs that -->
    <!-- Lock-step recording feeds record_* (quad/runtime/record_feed.h): a sample is a batch of 32
         steps of a group of 8 vehicles (the key: writer and group); 16 batches (512 steps) of
         history per group, far more than the 96 steps
         the plant's flow control lets the recorder lag. -->
    <data_writer profile_name="lockstep_record_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>8192</max_samples>
          <max_instances>512</max_instances>
          <max_samples_per_instance>16</max_samples_per_instance>
          <allocated_samples>16</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>30</sec><nanosec>0</nanosec></max_blocking_time></reliability>
        <disable_heartbeat_piggyback>true</disable_heartbeat_piggyback>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod><nackSupressionDuration><sec>0</sec><nanosec>10000000</nanosec></nackSupressionDuration></times>
    </data_writer>
    <data_reader profile_name="lockstep_record_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>8192</max_samples>
          <max_instances>512</max_instances>
          <max_samples_per_instance>16</max_samples_per_instance>
          <allocated_samples>16</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>
    <data_writer profile_name="lockstep_record_actuator_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>8192</max_samples>
          <max_instances>512</max_instances>
          <max_samples_per_instance>16</max_samples_per_instance>
          <allocated_samples>16</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>30</sec><nanosec>0</nanosec></max_blocking_time></reliability>
        <disable_heartbeat_piggyback>true</disable_heartbeat_piggyback>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <ownership><kind>SHARED</kind></ownership>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod><nackSupressionDuration><sec>0</sec><nanosec>10000000</nanosec></nackSupressionDuration></times>
    </data_writer>
    <data_reader profile_name="lockstep_record_actuator_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>8192</max_samples>
          <max_instances>512</max_instances>
          <max_samples_per_instance>16</max_samples_per_instance>
          <allocated_samples>16</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <ownership><kind>SHARED</kind></ownership>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>

    <!-- real time -->
    <data_writer profile_name="realtime_loop_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>512</max_samples>
          <max_instances>512</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
          <allocated_samples>1</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <liveliness>
          <kind>MANUAL_BY_TOPIC</kind>
          <lease_duration><sec>0</sec><nanosec>100000000</nanosec></lease_duration>
        </liveliness>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_writer>
    <!-- depth 4: an instance is a writer's sample set (sample_set.h); a set that came in a step's
         second part must not replace its first before the service takes them -->
    <data_reader profile_name="realtime_loop_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>4</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>2048</max_samples>
          <max_instances>512</max_instances>
          <max_samples_per_instance>4</max_samples_per_instance>
          <allocated_samples>4</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <liveliness>
          <kind>MANUAL_BY_TOPIC</kind>
          <lease_duration><sec>0</sec><nanosec>100000000</nanosec></lease_duration>
        </liveliness>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>
    <data_writer profile_name="realtime_actuator_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>512</max_samples>
          <max_instances>512</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
          <allocated_samples>1</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <liveliness>
          <kind>MANUAL_BY_TOPIC</kind>
          <lease_duration><sec>0</sec><nanosec>100000000</nanosec></lease_duration>
        </liveliness>
        <ownership><kind>SHARED</kind></ownership>
        <ownershipStrength><value>10</value></ownershipStrength>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_writer>
    <!-- hot standby (quad_attitude with its standby flag): strength 5, so readers follow it only while the primary (10) is not alive -->
    <data_writer profile_name="realtime_actuator_standby_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>512</max_samples>
          <max_instances>512</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
          <allocated_samples>1</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <liveliness>
          <kind>MANUAL_BY_TOPIC</kind>
          <lease_duration><sec>0</sec><nanosec>100000000</nanosec></lease_duration>
        </liveliness>
        <ownership><kind>SHARED</kind></ownership>
        <ownershipStrength><value>5</value></ownershipStrength>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_writer>
    <data_reader profile_name="realtime_actuator_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>4</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>2048</max_samples>
          <max_instances>512</max_instances>
          <max_samples_per_instance>4</max_samples_per_instance>
          <allocated_samples>4</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <liveliness>
          <kind>MANUAL_BY_TOPIC</kind>
          <lease_duration><sec>0</sec><nanosec>100000000</nanosec></lease_duration>
        </liveliness>
        <ownership><kind>SHARED</kind></ownership>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>
    <!-- Real-time recording feeds record_* (quad/runtime/record_feed.h): batches of 32 steps of
         a group of 8 vehicles, RELIABLE but KEEP_LAST 8 per group on the writer (a write never
         waits for the monitor), 32 on the reader: the recorder takes them on its main thread,
         so its reader's history is its queue, 4 s at 250 Hz, and a recorder that lags more
         loses the oldest batches and counts those steps as incomplete. VOLATILE (a monitor
         that joins late records from then on), no liveliness lease. -->
    <data_writer profile_name="realtime_record_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>4096</max_samples>
          <max_instances>512</max_instances>
          <max_samples_per_instance>8</max_samples_per_instance>
          <allocated_samples>8</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time></reliability>
        <disable_heartbeat_piggyback>true</disable_heartbeat_piggyback>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod><nackSupressionDuration><sec>0</sec><nanosec>10000000</nanosec></nackSupressionDuration></times>
    </data_writer>
    <data_reader profile_name="realtime_record_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>32</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>16384</max_samples>
          <max_instances>512</max_instances>
          <max_samples_per_instance>32</max_samples_per_instance>
          <allocated_samples>8</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>
    <data_writer profile_name="realtime_record_actuator_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>4096</max_samples>
          <max_instances>512</max_instances>
          <max_samples_per_instance>8</max_samples_per_instance>
          <allocated_samples>8</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time></reliability>
        <disable_heartbeat_piggyback>true</disable_heartbeat_piggyback>
        <liveliness><kind>MANUAL_BY_TOPIC</kind><lease_duration><sec>0</sec><nanosec>250000000</nanosec></lease_duration></liveliness>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod><nackSupressionDuration><sec>0</sec><nanosec>10000000</nanosec></nackSupressionDuration></times>
    </data_writer>
    <!-- its recording feed, likewise -->
    <data_writer profile_name="realtime_record_actuator_standby_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>4096</max_samples>
          <max_instances>512</max_instances>
          <max_samples_per_instance>8</max_samples_per_instance>
          <allocated_samples>8</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>0</sec><nanosec>100000000</nanosec></max_blocking_time></reliability>
        <disable_heartbeat_piggyback>true</disable_heartbeat_piggyback>
        <liveliness><kind>MANUAL_BY_TOPIC</kind><lease_duration><sec>0</sec><nanosec>250000000</nanosec></lease_duration></liveliness>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times><heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod><nackSupressionDuration><sec>0</sec><nanosec>10000000</nanosec></nackSupressionDuration></times>
    </data_writer>
    <data_reader profile_name="realtime_record_actuator_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>32</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>16384</max_samples>
          <max_instances>512</max_instances>
          <max_samples_per_instance>32</max_samples_per_instance>
          <allocated_samples>8</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <liveliness><kind>MANUAL_BY_TOPIC</kind><lease_duration><sec>0</sec><nanosec>250000000</nanosec></lease_duration></liveliness>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>

    <!-- configuration: mission, faults, commands -->
    <data_writer profile_name="config_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>512</max_samples>
          <max_instances>512</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
          <allocated_samples>1</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>30</sec><nanosec>0</nanosec></max_blocking_time></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_writer>
    <data_reader profile_name="config_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>512</max_samples>
          <max_instances>512</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
          <allocated_samples>1</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>
  </profiles>
</dds>
