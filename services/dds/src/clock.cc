#include "quad/dds/clock.h"

#include <time.h>

namespace quad::dds {

long long WallClock::now_ns() const {
  timespec ts;
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<long long>(ts.tv_sec) * 1000000000LL + ts.tv_nsec + offset_ns_;
}

}  // namespace quad::dds
