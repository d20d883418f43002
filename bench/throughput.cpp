// Throughput of the oracle (issue "Model files…", §6): guard requests on chapter.json and flow
// requests on two_link_arm.json, in double, answered in-process by Oracle::answer_text as `rbhd
// query` answers each line (reading the JSON line, answering, writing the answer line).
// Run: ./build/rbhd_bench examples/models  [seconds per case]
#include "rbhd/io/oracle.hpp"

#include <chrono>
#include <iostream>
#include <string>
#include <vector>

namespace {

double rate(rbhd::Oracle& o, const std::vector<std::string>& lines, double seconds) {
  using clock = std::chrono::steady_clock;
  std::size_t answered = 0, bytes = 0;
  std::string text;
  const auto start = clock::now();
  double elapsed = 0;
  while (elapsed < seconds) {
    for (const auto& l : lines) {
      text.clear();
      o.answer_text(l, text);
      bytes += text.size();
    }
    answered += lines.size();
    elapsed = std::chrono::duration<double>(clock::now() - start).count();
  }
  if (bytes == 0) std::cerr << "no output\n";
  return static_cast<double>(answered) / elapsed;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : "examples/models";
  const double seconds = argc > 2 ? std::stod(argv[2]) : 2.0;
  rbhd::Oracle chapter(rbhd::load_model(dir + "/chapter.json"));
  std::vector<std::string> guards = {
      R"({"op":"guard","mode":["1"],"q":[-1,1],"qd":[-5,0]})",
      R"({"op":"guard","mode":[],"q":[0.5,1],"qd":[0.25,2]})",
      R"({"op":"guard","mode":["1"],"q":[0.5,1],"qd":[1,0],"u":[0,-1]})",
      R"({"op":"guard","mode":["1","2"],"q":[2,1],"qd":[0,0],"u":[-1,1]})",
      R"({"op":"guard","mode":[],"q":[0,0],"qd":[1,1],"u":[0,-9.81]})"};
  rbhd::Oracle arm(rbhd::load_model(dir + "/two_link_arm.json"));
  std::vector<std::string> flows = {
      R"({"op":"flow","mode":[],"q":[0.5,1],"qd":[1,-1],"u":[1,-2]})",
      R"({"op":"flow","mode":[],"q":[-0.3,2],"qd":[0.2,0.1],"u":[0,0]})"};
  for (const auto& l : guards)
    if (!chapter.answer_line(l)["ok"].get<bool>()) return 1;
  for (const auto& l : flows)
    if (!arm.answer_line(l)["ok"].get<bool>()) return 1;
  std::cout << "guard on chapter.json (double): " << static_cast<long>(rate(chapter, guards, seconds)) << " requests/s\n";
  std::cout << "flow on two_link_arm.json (double): " << static_cast<long>(rate(arm, flows, seconds)) << " requests/s\n";
  return 0;
}
