// Per-vehicle slots (quad/common/vehicle_slots.h): an id keeps its state whatever the order of
// lookups and additions, iteration is in id order (as over a std::map), and a walk with
// after() meets a vehicle added between its steps.
#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <vector>

#include "quad/common/vehicle_slots.h"

using quad::VehicleSlots;

TEST(VehicleSlots, AnIdKeepsItsStateWhateverTheOrderOfLookups) {
  VehicleSlots<int> slots;
  for (int round = 0; round < 3; ++round)
    for (const unsigned id : {900000000u, 3u, 17u}) slots[id] += static_cast<int>(id % 100);
  // Another order, and an id met for the first time in the middle.
  for (const unsigned id : {17u, 5u, 900000000u}) slots[id] += 1;
  ASSERT_EQ(slots.size(), 4u);
  EXPECT_EQ(slots.at(900000000u), 3 * 0 + 1);
  EXPECT_EQ(slots.at(3u), 3 * 3);
  EXPECT_EQ(slots.at(17u), 3 * 17 + 1);
  EXPECT_EQ(slots.at(5u), 1);
  EXPECT_TRUE(slots.find(4u) == nullptr);
  const int* found = slots.find(17u);
  ASSERT_TRUE(found != nullptr);
  const int value = *found;
  EXPECT_EQ(value, 52);
  EXPECT_THROW(static_cast<const VehicleSlots<int>&>(slots).at(4u), std::out_of_range);
}

TEST(VehicleSlots, IterationIsInIdOrderWhateverTheOrderOfAdditions) {
  VehicleSlots<std::unique_ptr<int>> slots;  // a state that can only move
  for (const unsigned id : {9u, 2u, 7u, 0u}) slots.emplace(id, std::make_unique<int>(10 * id));
  std::vector<unsigned> order;
  for (const auto& [id, value] : slots) {
    order.push_back(id);
    EXPECT_EQ(*value, static_cast<int>(10 * id));
  }
  EXPECT_EQ(order, (std::vector<unsigned>{0, 2, 7, 9}));
  // Adding one already there keeps its state.
  EXPECT_EQ(*slots.emplace(7u, std::make_unique<int>(-1)), 70);
}

TEST(VehicleSlots, AWalkWithAfterMeetsAVehicleAddedBetweenItsSteps) {
  VehicleSlots<int> slots;
  slots[10] = 1;
  slots[30] = 3;
  std::vector<unsigned> met;
  auto it = slots.begin();
  met.push_back(it->vehicle);  // 10
  slots[20] = 2;               // added behind the walk's position, before its next step
  for (auto next = slots.after(met.back()); next != slots.end(); next = slots.after(met.back()))
    met.push_back(next->vehicle);
  EXPECT_EQ(met, (std::vector<unsigned>{10, 20, 30}));
}
