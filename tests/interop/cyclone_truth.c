/* A reader of a run's `truth` topic written with Eclipse Cyclone DDS (not Fast DDS), with the
 * types idlc makes from idl/Quad.idl: what another DDS implementation needs to join a run is
 * the domain, the run's partition (quad.<run id>) and a way to discover it. A `truth` sample
 * is a TruthSet: one writer's vehicles of one step. Prints every vehicle's state it takes as
 * "vehicle,step,p_x,p_y,p_z" (%.17g: the doubles exactly) until it has COUNT of them or
 * SECONDS have passed; exit 0 when it has COUNT, 1 otherwise, 2 on bad arguments.
 *
 *   cyclone_truth DOMAIN RUN_ID COUNT SECONDS
 */
#include <dds/dds.h>
#include <stdio.h>
#include <stdlib.h>

#include "Quad.h"

int main(int argc, char** argv) {
  if (argc != 5) {
    fprintf(stderr, "usage: cyclone_truth DOMAIN RUN_ID COUNT SECONDS\n");
    return 2;
  }
  const dds_domainid_t domain = (dds_domainid_t)atoi(argv[1]);
  char partition[64];
  snprintf(partition, sizeof partition, "quad.%s", argv[2]);
  const long count = atol(argv[3]);
  const double seconds = atof(argv[4]);
  const dds_entity_t participant = dds_create_participant(domain, NULL, NULL);
  if (participant < 0) {
    fprintf(stderr, "cyclone_truth: dds_create_participant: %s\n", dds_strretcode(-participant));
    return 1;
  }
  const dds_entity_t topic =
      dds_create_topic(participant, &quad_msgs_TruthSet_desc, "truth", NULL, NULL);
  dds_qos_t* qos = dds_create_qos();
  const char* partitions[] = {partition};
  dds_qset_partition(qos, 1, partitions);
  const dds_entity_t subscriber = dds_create_subscriber(participant, qos, NULL);
  dds_delete_qos(qos);
  const dds_entity_t reader = dds_create_reader(subscriber, topic, NULL, NULL);
  if (topic < 0 || subscriber < 0 || reader < 0) {
    fprintf(stderr, "cyclone_truth: cannot create the topic, subscriber or reader\n");
    return 1;
  }
  long got = 0;
  const dds_time_t end = dds_time() + (dds_time_t)(seconds * 1e9);
  while (got < count && dds_time() < end) {
    void* samples[16] = {NULL};
    dds_sample_info_t infos[16];
    const int n = dds_take(reader, samples, infos, 16, 16);
    for (int i = 0; i < n && got < count; ++i) {
      if (!infos[i].valid_data) continue;
      const quad_msgs_TruthSet* set = (const quad_msgs_TruthSet*)samples[i];
      for (uint32_t j = 0; j < set->items._length && got < count; ++j, ++got) {
        const quad_msgs_Truth* s = &set->items._buffer[j];
        printf("%u,%llu,%.17g,%.17g,%.17g\n", s->vehicle_id, (unsigned long long)s->header.step,
               s->p_W[0], s->p_W[1], s->p_W[2]);
      }
    }
    if (n > 0) dds_return_loan(reader, samples, n);
    dds_sleepfor(DDS_MSECS(5));
  }
  dds_delete(participant);
  fprintf(stderr, "cyclone_truth: %ld of %ld samples\n", got, count);
  return got >= count ? 0 : 1;
}
