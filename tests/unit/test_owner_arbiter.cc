// Reader-side exclusive ownership of a vehicle's commands (quad/dds/owner_arbiter.h): the
// strongest writer heard within the lease owns the vehicle, as DDS EXCLUSIVE ownership says.
// Times in ns; the lease is the real-time actuator profiles' 0.1 s.
#include <gtest/gtest.h>

#include "quad/dds/owner_arbiter.h"

using quad::dds::OwnerArbiter;

namespace {
constexpr long long kMs = 1000000;
constexpr long long kLease = 100 * kMs;
constexpr int kPrimary = 1, kStandby = 2, kRestarted = 3;  // writer ids
}  // namespace

TEST(OwnerArbiter, TheFirstWriterHeardOwnsTheVehicle) {
  OwnerArbiter<int> a(kLease);
  EXPECT_TRUE(a.accept(0, kStandby, 5, 0));
  EXPECT_TRUE(a.accept(0, kStandby, 5, 2 * kMs));
  EXPECT_EQ(a.changes(), 0);
}

TEST(OwnerArbiter, AStrongerWriterTakesOverAtItsFirstSample) {
  OwnerArbiter<int> a(kLease);
  a.accept(0, kStandby, 5, 0);
  EXPECT_TRUE(a.accept(0, kPrimary, 10, 1 * kMs));
  EXPECT_FALSE(a.accept(0, kStandby, 5, 2 * kMs));  // the primary is alive: 1 ms < 100 ms
  EXPECT_TRUE(a.accept(0, kPrimary, 10, 3 * kMs));
  EXPECT_EQ(a.changes(), 1);
}

TEST(OwnerArbiter, AWeakerWriterTakesOverOnlyAfterTheOwnersLease) {
  OwnerArbiter<int> a(kLease);
  a.accept(0, kPrimary, 10, 0);                       // last heard at 0: alive until 100 ms
  EXPECT_FALSE(a.accept(0, kStandby, 5, 100 * kMs));  // 100 ms: not beyond the lease
  EXPECT_TRUE(a.accept(0, kStandby, 5, 102 * kMs));   // 102 ms: the primary is not alive
  // The primary back (a respawned one, or a stall over): stronger, so it takes over again.
  EXPECT_TRUE(a.accept(0, kPrimary, 10, 110 * kMs));
  EXPECT_FALSE(a.accept(0, kStandby, 5, 112 * kMs));
  EXPECT_EQ(a.changes(), 2);
}

TEST(OwnerArbiter, ARestartedWriterOfTheSameStrengthWaitsForTheDeadOnesLease) {
  // The case Fast DDS 2.9's EXCLUSIVE ownership sometimes never handed over.
  OwnerArbiter<int> a(kLease);
  a.accept(0, kPrimary, 10, 0);
  EXPECT_FALSE(a.accept(0, kRestarted, 10, 50 * kMs));  // a tie with a live owner keeps it
  EXPECT_TRUE(a.accept(0, kRestarted, 10, 150 * kMs));
  EXPECT_FALSE(a.accept(0, kPrimary, 10, 151 * kMs));  // now the tie keeps the new one
}

TEST(OwnerArbiter, OwnershipIsPerVehicle) {
  OwnerArbiter<int> a(kLease);
  a.accept(0, kPrimary, 10, 0);
  EXPECT_TRUE(a.accept(1, kStandby, 5, 1 * kMs));  // vehicle 1 has no owner yet
  EXPECT_FALSE(a.accept(0, kStandby, 5, 1 * kMs));
}

TEST(OwnerArbiter, WithAnInfiniteLeaseOnlyAnUnmatchedOwnerPasses) {
  OwnerArbiter<int> a(0);  // lock-step profiles: no liveliness lease
  a.accept(0, kPrimary, 10, 0);
  a.accept(1, kPrimary, 10, 0);
  EXPECT_FALSE(a.accept(0, kRestarted, 10, 3600LL * 1000 * kMs));  // an hour of silence
  a.forget(kPrimary);
  EXPECT_TRUE(a.accept(0, kRestarted, 10, 3600LL * 1000 * kMs));
  EXPECT_TRUE(a.accept(1, kStandby, 5, 3600LL * 1000 * kMs));  // every vehicle it owned
  EXPECT_EQ(a.changes(), 2);
}
