// The processes of a run by their role: the four of the loop, the recorder, and the launcher's
// helpers (a discovery server, a remote launcher). A name is the role's as the deployment
// files, the process names ("observer-0") and the executables ("quad_observer") write it.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace quad {

enum class Role { Plant, Observer, Position, Attitude, Recorder, Discovery, Launcher };

// The roles a deployment's host may run, in the order they are listed in messages.
inline constexpr std::array<Role, 5> kHostRoles = {Role::Plant, Role::Observer, Role::Position,
                                                   Role::Attitude, Role::Recorder};
// The loop's roles, in the order the launcher starts them: the services, then the plant.
inline constexpr std::array<Role, 4> kLoopRoles = {Role::Observer, Role::Position, Role::Attitude,
                                                   Role::Plant};

constexpr const char* to_string(Role r) {
  switch (r) {
    case Role::Plant:
      return "plant";
    case Role::Observer:
      return "observer";
    case Role::Position:
      return "position";
    case Role::Attitude:
      return "attitude";
    case Role::Recorder:
      return "recorder";
    case Role::Discovery:
      return "discovery";
    case Role::Launcher:
      return "launcher";
  }
  return "?";
}

// The role of a name, or none for another name.
inline std::optional<Role> parse_role(std::string_view name) {
  for (Role r : {Role::Plant, Role::Observer, Role::Position, Role::Attitude, Role::Recorder,
                 Role::Discovery, Role::Launcher})
    if (name == to_string(r)) return r;
  return std::nullopt;
}

// "plant, observer, position, attitude, recorder": the roles a host may run, for messages.
inline std::string host_roles_list() {
  std::string s;
  for (Role r : kHostRoles) s += (s.empty() ? "" : ", ") + std::string(to_string(r));
  return s;
}

// The loop's controllers: a process that reads and writes loop topics between the plants.
constexpr bool is_controller(Role r) {
  return r == Role::Observer || r == Role::Position || r == Role::Attitude;
}

}  // namespace quad
