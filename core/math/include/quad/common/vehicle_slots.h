// Per-vehicle state found by vehicle id on a sample path (a role service's vehicles, a reader
// stage's per-vehicle records): the slots are kept in a vector sorted by id, and a lookup
// first tries the slot after the previous one, which is the next vehicle's when samples come
// in id order at every step (a sample set's do); otherwise a binary search. Iteration is in id
// order, as over a std::map, without a node per vehicle or pointer chasing per lookup.
//
// Adding a vehicle moves the slots after it: references and pointers into the slots stay valid
// only until the next vehicle is added.
//
// Pure (std only); not thread-safe (its owner's lock guards it, if it has one).
#pragma once

#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace quad {

template <typename T>
class VehicleSlots {
 public:
  struct Slot {
    unsigned vehicle;
    T value;
  };
  using iterator = typename std::vector<Slot>::iterator;
  using const_iterator = typename std::vector<Slot>::const_iterator;

  // The vehicle's state, or nullptr for a vehicle not here.
  T* find(unsigned vehicle) {
    const std::size_t i = index_of(vehicle);
    return i < slots_.size() ? &slots_[i].value : nullptr;
  }
  const T* find(unsigned vehicle) const {
    const std::size_t i = index_of(vehicle);
    return i < slots_.size() ? &slots_[i].value : nullptr;
  }
  // The vehicle's state; throws std::out_of_range for a vehicle not here (as std::map::at).
  const T& at(unsigned vehicle) const {
    if (const T* t = find(vehicle)) return *t;
    throw std::out_of_range("no vehicle " + std::to_string(vehicle));
  }
  T& at(unsigned vehicle) {
    return const_cast<T&>(static_cast<const VehicleSlots&>(*this).at(vehicle));
  }
  // The vehicle's state, added as T{} if it is not here yet (as std::map::operator[]).
  T& operator[](unsigned vehicle) {
    if (T* t = find(vehicle)) return *t;
    return emplace(vehicle, T{});
  }
  // Adds a vehicle that is not here yet (one already here keeps its state: returned as is).
  T& emplace(unsigned vehicle, T&& value) {
    const auto it = lower(vehicle);
    if (it != slots_.end() && it->vehicle == vehicle) return it->value;
    return slots_.insert(it, Slot{vehicle, std::move(value)})->value;
  }
  // The first slot of a vehicle after `vehicle` (end() if none): a walk over the slots that
  // stays right while vehicles are added between its steps.
  const_iterator after(unsigned vehicle) const {
    return std::upper_bound(slots_.begin(), slots_.end(), vehicle,
                            [](unsigned v, const Slot& s) { return v < s.vehicle; });
  }

  bool empty() const { return slots_.empty(); }
  std::size_t size() const { return slots_.size(); }
  iterator begin() { return slots_.begin(); }
  iterator end() { return slots_.end(); }
  const_iterator begin() const { return slots_.begin(); }
  const_iterator end() const { return slots_.end(); }

 private:
  typename std::vector<Slot>::const_iterator lower(unsigned vehicle) const {
    return std::lower_bound(slots_.begin(), slots_.end(), vehicle,
                            [](const Slot& s, unsigned v) { return s.vehicle < v; });
  }
  typename std::vector<Slot>::iterator lower(unsigned vehicle) {
    return std::lower_bound(slots_.begin(), slots_.end(), vehicle,
                            [](const Slot& s, unsigned v) { return s.vehicle < v; });
  }
  // The vehicle's slot, or size() if it has none.
  std::size_t index_of(unsigned vehicle) const {
    if (guess_ < slots_.size() && slots_[guess_].vehicle == vehicle) return guess_++;
    const auto it = lower(vehicle);
    if (it == slots_.end() || it->vehicle != vehicle) return slots_.size();
    const auto i = static_cast<std::size_t>(it - slots_.begin());
    guess_ = i + 1;
    return i;
  }
  std::vector<Slot> slots_;        // sorted by vehicle
  mutable std::size_t guess_ = 0;  // where the next lookup looks first
};

}  // namespace quad
