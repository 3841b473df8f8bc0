// What the typed endpoints need to know of a message type: whether it is a loop sample
// (keyed by vehicle, stamped), whether it carries its writer's ownership strength, and what
// its topic carries on the wire (the sample itself, or its sample set: sample_set.h).
#pragma once

#include <type_traits>
#include <utility>

#include "quad/dds/sample_set.h"

namespace quad::dds {

// A loop sample: keyed by vehicle, with a step and a send stamp in its header.
template <typename Msg, typename = void>
struct is_stamped : std::false_type {};
// A sample keyed by vehicle.
template <typename Msg, typename = void>
struct has_vehicle_id : std::false_type {};
template <typename Msg>
struct has_vehicle_id<Msg, std::void_t<decltype(std::declval<const Msg&>().vehicle_id())>>
    : std::true_type {};

// A sample that carries its writer's ownership strength: its readers arbitrate (owner_arbiter.h).
template <typename Msg, typename = void>
struct has_strength : std::false_type {};
template <typename Msg>
struct has_strength<Msg, std::void_t<decltype(std::declval<const Msg&>().strength())>>
    : std::true_type {};

template <typename Msg>
struct is_stamped<Msg, std::void_t<decltype(std::declval<const Msg&>().vehicle_id()),
                                   decltype(std::declval<const Msg&>().header().send_time_ns())>>
    : std::true_type {};

// What a topic of Msg carries on the wire: Msg, or its sample set (sample_set.h).
template <typename Msg, typename = void>
struct wire_type {
  using type = Msg;
};
template <typename Msg>
struct wire_type<Msg, std::enable_if_t<has_set<Msg>::value>> {
  using type = typename set_of<Msg>::type;
};

}  // namespace quad::dds
