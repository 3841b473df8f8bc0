#include "foxglove_tap.h"

#include <nlohmann/json.hpp>

namespace quad {

void FoxgloveTap::status(const std::uint8_t* data, std::size_t size) {
  const auto j = nlohmann::json::parse(data, data + size, nullptr, false);
  if (!j.is_object() || !j.contains("event") || !j["event"].is_string()) return;
  const std::string text = j["event"].get<std::string>();
  const std::string topic =
      j.contains("topic") && j["topic"].is_string() ? j["topic"].get<std::string>() : "";
  const bool bad =
      text.find("lost") != std::string::npos || text.find("failsafe") != std::string::npos ||
      text.find("missed") != std::string::npos || text.find("crash") != std::string::npos;
  server_.status(bad ? 1 : 0, topic.empty() ? text : topic + ": " + text);
}

}  // namespace quad
