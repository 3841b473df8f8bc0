#include "quad/monitor/links_csv.h"

#include <charconv>

namespace quad {
namespace {

std::string header() {
  std::string h;
  for (const auto& c : link_columns()) h += c + ",";
  h.back() = '\n';
  return h;
}

template <typename T>
void field(std::string& line, T x) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, x);  // shortest round trip
  line.append(buf, res.ptr);
  line.push_back(',');
}

// Topic and reader names are our own (letters, digits, '_', '-'); a comma or a quote would
// break a row, so they are replaced.
void name(std::string& line, const std::string& s) {
  for (char c : s) line.push_back(c == ',' || c == '"' || c == '\n' ? '_' : c);
  line.push_back(',');
}

}  // namespace

const std::vector<std::string>& link_columns() {
  static const std::vector<std::string> columns = {"t",
                                                   "wall_ns",
                                                   "topic",
                                                   "reader",
                                                   "vehicle",
                                                   "samples",
                                                   "rate_hz",
                                                   "latency_p50_us",
                                                   "latency_p99_us",
                                                   "lost",
                                                   "out_of_order",
                                                   "deadline_missed",
                                                   "liveliness_lost",
                                                   "writer_changes",
                                                   "refused",
                                                   "gap_max_s"};
  return columns;
}

LinksCsvWriter::LinksCsvWriter(const std::filesystem::path& path) : file_(path, header()) {}

void LinksCsvWriter::write(const LinkRow& r) {
  std::string line;
  field(line, r.t);
  field(line, r.wall_ns);
  name(line, r.topic);
  name(line, r.reader);
  field(line, r.vehicle);
  field(line, r.samples);
  field(line, r.rate_hz);
  field(line, r.latency_p50_us);
  field(line, r.latency_p99_us);
  for (long long n :
       {r.lost, r.out_of_order, r.deadline_missed, r.liveliness_lost, r.writer_changes, r.refused})
    field(line, n);
  field(line, r.gap_max_s);
  line.back() = '\n';
  file_.append(line);
}

}  // namespace quad
