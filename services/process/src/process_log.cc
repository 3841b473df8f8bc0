#include "quad/process/process_log.h"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <fastdds/dds/log/Log.hpp>
#include <memory>
#include <string>

namespace quad::dds {
namespace {

namespace fdds = eprosima::fastdds::dds;

std::atomic<long> errors{0}, warnings{0}, infos{0}, shm_startup{0};
std::atomic<int> shm_startup_expected{0};

// Called on Fast DDS's log thread. Holds the logger, so that it outlives the static teardown.
class Consumer : public fdds::LogConsumer {
 public:
  explicit Consumer(std::shared_ptr<spdlog::logger> log) : log_(std::move(log)) {}
  void Consume(const fdds::Log::Entry& e) override {
    const char* category = e.context.category ? e.context.category : "";
    switch (e.kind) {
      case fdds::Log::Error:
        ++errors;
        log_->error("Fast DDS {}: {}", category, e.message);
        break;
      case fdds::Log::Warning:
        ++warnings;
        if (e.message.rfind("Buffer is being invalidated", 0) == 0 && take_expected()) {
          ++shm_startup;
          log_->debug("Fast DDS {}: {} (the shared-memory transport's start-up, expected once)",
                      category, e.message);
          break;
        }
        log_->warn("Fast DDS {}: {}", category, e.message);
        break;
      default:
        ++infos;
        log_->debug("Fast DDS {}: {}", category, e.message);
        break;
    }
  }

 private:
  static bool take_expected() {
    int n = shm_startup_expected.load();
    while (n > 0 && !shm_startup_expected.compare_exchange_weak(n, n - 1)) {
    }
    return n > 0;
  }
  std::shared_ptr<spdlog::logger> log_;
};

bool set(const char* name) {  // set and not empty (and not "0")
  const char* v = std::getenv(name);
  return v != nullptr && *v != '\0' && std::string(v) != "0";
}

}  // namespace

bool colour_wanted(int fd) {
  if (set("NO_COLOR")) return false;
  return set("CLICOLOR_FORCE") || ::isatty(fd);
}

void setup_process_log(const std::string& name) {
  if (set("NO_COLOR") || set("CLICOLOR_FORCE")) {
    auto log = spdlog::stdout_color_mt(
        "quad", set("NO_COLOR") ? spdlog::color_mode::never : spdlog::color_mode::always);
    log->set_level(spdlog::default_logger()->level());
    spdlog::set_default_logger(log);
  }
  spdlog::set_pattern("[%H:%M:%S.%e] [" + name + "] [%^%l%$] %v");
  fdds::Log::ClearConsumers();  // Fast DDS's own: colour on stdout, its own format
  fdds::Log::RegisterConsumer(std::make_unique<Consumer>(spdlog::default_logger()));
}

nlohmann::json fastdds_log_counts() {
  return {{"errors", errors.load()},
          {"warnings", warnings.load()},
          {"infos", infos.load()},
          {"shm_startup_warnings", shm_startup.load()}};
}

void expect_shm_startup_warnings(int n) { shm_startup_expected += n; }

void flush_fastdds_log() { fdds::Log::Flush(); }

}  // namespace quad::dds
