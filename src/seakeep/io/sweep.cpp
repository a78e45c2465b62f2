// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: The seakeep authors

#include "seakeep/io/sweep.hpp"

#include "seakeep/core/error.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <numeric>
#include <sstream>

namespace seakeep::io {

namespace {

using Clock = std::chrono::steady_clock;

constexpr std::string_view checkpoint_magic = "seakeep-checkpoint 1";

std::string checkpoint_name(std::size_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "unit-%05zu.ckpt", index);
  return name;
}

// The checkpoint file of one unit: a header naming the case and the unit, the payload, and a
// hash of everything before it (a file cut short by a kill is not taken).
std::string checkpoint_text(const SweepUnit& unit, const std::string& case_fingerprint, const std::string& payload) {
  std::string text = std::string(checkpoint_magic) + "\ncase " + case_fingerprint + "\nunit " + unit.key + "\nname " +
                     unit.name + "\npayload " + std::to_string(payload.size()) + "\n" + payload + "\n";
  return text + "end " + hex16(fnv1a(text)) + "\n";
}

// The payload of a valid checkpoint for this case and unit, or why it is not taken.
bool read_checkpoint(const std::filesystem::path& file, const SweepUnit& unit, const std::string& case_fingerprint,
                     std::string& payload) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return false;
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  const std::size_t end = text.rfind("end ");
  if (end == std::string::npos || text.substr(end) != "end " + hex16(fnv1a(text.substr(0, end))) + "\n") return false;
  // The name line is for readers only (it holds the case file's path, which may be spelt another way).
  const std::string head = std::string(checkpoint_magic) + "\ncase " + case_fingerprint + "\nunit " + unit.key + "\nname ";
  if (text.compare(0, head.size(), head) != 0) return false;
  const std::size_t size_at = text.find("\npayload ", head.size());
  if (size_at == std::string::npos) return false;
  const std::size_t eol = text.find('\n', size_at + 1);
  if (eol == std::string::npos) return false;
  const std::size_t n = std::strtoull(text.c_str() + size_at + 9, nullptr, 10);
  if (eol + 1 + n + 1 != end) return false;
  payload = text.substr(eol + 1, n);
  return true;
}

void write_atomically(const std::filesystem::path& file, const std::string& text, int rank) {
  const std::filesystem::path tmp =
      file.string() + ".tmp-" + std::to_string(rank) + "-" + std::to_string(static_cast<long>(::getpid()));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) throw Error(tmp.string() + ": cannot write the checkpoint");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec) throw Error(file.string() + ": cannot write the checkpoint: " + ec.message());
}

// SEAKEEP_FAIL_UNITS="3,7" (1-based unit numbers) makes those units throw before they start:
// the tests' way to exercise the failure path (docs/running-large-sweeps.md), unset otherwise.
bool injected_failure(std::size_t index) {
  const char* list = std::getenv("SEAKEEP_FAIL_UNITS");
  if (list == nullptr) return false;
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!item.empty() && std::strtoull(item.c_str(), nullptr, 10) == index + 1) return true;
  return false;
}

std::string index_list(const std::vector<std::size_t>& indices) {
  RecordWriter w;
  w.add(indices.size());
  for (const std::size_t i : indices) w.add(i);
  return w.str();
}

}  // namespace

std::uint64_t fnv1a(std::string_view bytes, std::uint64_t seed) {
  std::uint64_t h = seed;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::string hex16(std::uint64_t h) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

RecordWriter& RecordWriter::add(double x) {
  char text[40];
  std::snprintf(text, sizeof text, "%a", x);
  out_ += text;
  out_ += ' ';
  return *this;
}

RecordWriter& RecordWriter::add(std::size_t n) {
  out_ += std::to_string(n);
  out_ += ' ';
  return *this;
}

RecordWriter& RecordWriter::add_text(std::string_view text) {
  add(text.size());
  out_ += text;
  out_ += ' ';
  return *this;
}

std::string_view RecordReader::token() {
  const std::size_t end = in_.find(' ', pos_);
  if (end == std::string_view::npos) throw Error("record ends early at byte " + std::to_string(pos_));
  const std::string_view t = in_.substr(pos_, end - pos_);
  pos_ = end + 1;
  return t;
}

double RecordReader::number() {
  const std::string t(token());
  char* end = nullptr;
  const double x = std::strtod(t.c_str(), &end);
  if (t.empty() || end != t.c_str() + t.size()) throw Error("record: not a number: '" + t + "'");
  return x;
}

std::size_t RecordReader::count() {
  const std::string t(token());
  char* end = nullptr;
  const unsigned long long n = std::strtoull(t.c_str(), &end, 10);
  if (t.empty() || end != t.c_str() + t.size()) throw Error("record: not a count: '" + t + "'");
  return static_cast<std::size_t>(n);
}

std::string RecordReader::text() {
  const std::size_t n = count();
  if (pos_ + n + 1 > in_.size() || in_[pos_ + n] != ' ') throw Error("record: text of " + std::to_string(n) + " bytes cut short");
  std::string t(in_.substr(pos_, n));
  pos_ += n + 1;
  return t;
}

std::vector<int> assign_units(const std::vector<double>& costs, int n_processes) {
  SEAKEEP_REQUIRE(n_processes >= 1, "a sweep needs at least one process, got " << n_processes);
  std::vector<std::size_t> order(costs.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return costs[a] > costs[b]; });
  std::vector<double> load(static_cast<std::size_t>(n_processes), 0.0);
  std::vector<int> owner(costs.size(), 0);
  for (const std::size_t i : order) {
    const auto least = std::min_element(load.begin(), load.end());  // the first of equal loads
    owner[i] = static_cast<int>(least - load.begin());
    *least += costs[i];
  }
  return owner;
}

std::vector<UnitOutcome> run_sweep(const std::vector<SweepUnit>& units,
                                   const std::function<std::string(std::size_t)>& compute, const SweepOptions& options,
                                   std::ostream& log) {
  const ProcessGroup one;
  const ProcessGroup& group = options.group != nullptr ? *options.group : one;
  const auto& dir = options.checkpoint_dir;

  // Rank 0 reads the checkpoints (resume) or clears them, and tells the others what is left.
  std::vector<UnitOutcome> outcomes(units.size());
  std::string reused_list;
  if (group.is_root()) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec || !std::filesystem::is_directory(dir))
      throw Error(dir.string() + ": cannot create the checkpoint folder" + (ec ? ": " + ec.message() : std::string()));
    std::vector<std::size_t> reused;
    for (std::size_t i = 0; i < units.size(); ++i) {
      const auto file = dir / checkpoint_name(i);
      if (options.resume && read_checkpoint(file, units[i], options.case_fingerprint, outcomes[i].payload)) {
        outcomes[i].done = outcomes[i].reused = true;
        reused.push_back(i);
      } else {
        std::filesystem::remove(file, ec);
      }
    }
    for (const auto& entry : std::filesystem::directory_iterator(dir, ec))  // stale units of a larger sweep
      if ((entry.path().extension() == ".ckpt" && entry.path().filename().string() >= checkpoint_name(units.size())) ||
          entry.path().filename().string().find(".ckpt.tmp-") != std::string::npos)  // a killed run's partial file
        std::filesystem::remove(entry.path(), ec);
    reused_list = index_list(reused);
    if (options.resume)
      log << "seakeep: resume: " << reused.size() << " of " << units.size() << " work units reused from checkpoints in "
          << dir.string() << ", " << units.size() - reused.size() << " to compute\n";
  }
  reused_list = group.broadcast(reused_list);
  if (!group.is_root()) {  // the folder may be another machine's
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
  }
  std::vector<bool> todo(units.size(), true);
  {
    RecordReader r(reused_list);
    const std::size_t n = r.count();
    for (std::size_t k = 0; k < n; ++k) todo.at(r.count()) = false;
  }
  std::vector<std::size_t> pending;
  std::vector<double> costs;
  for (std::size_t i = 0; i < units.size(); ++i)
    if (todo[i]) {
      pending.push_back(i);
      costs.push_back(units[i].cost);
    }
  const std::vector<int> owner = assign_units(costs, group.size());
  std::size_t mine = 0;
  for (const int o : owner) mine += o == group.rank() ? 1 : 0;
  // Each line is written at once: the processes share the terminal.
  if (group.distributed())
    log << ("seakeep: rank " + std::to_string(group.rank()) + " of " + std::to_string(group.size()) + ": " +
            std::to_string(mine) + " of " + std::to_string(pending.size()) + " work units\n");

  // This process's units, each checkpointed at once; a failure is recorded and the next goes on.
  RecordWriter mine_out;
  const std::string prefix =
      group.distributed() ? "seakeep: rank " + std::to_string(group.rank()) + ": " : std::string("seakeep: ");
  std::size_t n_done = 0;
  for (std::size_t k = 0; k < pending.size(); ++k) {
    if (owner[k] != group.rank()) continue;
    const std::size_t i = pending[k];
    const auto t0 = Clock::now();
    UnitOutcome& o = outcomes[i];
    o.rank = group.rank();
    try {
      if (injected_failure(i)) throw InputError("failure injected by SEAKEEP_FAIL_UNITS");
      o.payload = compute(i);
      write_atomically(dir / checkpoint_name(i), checkpoint_text(units[i], options.case_fingerprint, o.payload),
                       group.rank());
      o.done = true;
    } catch (const std::exception& e) {
      o.failure = units[i].name + ": " + describe_nested(e);
    } catch (...) {
      o.failure = units[i].name + ": unknown failure";
    }
    ++n_done;
    std::ostringstream line;
    line << prefix << "unit " << i + 1 << "/" << units.size() << " (" << n_done << "/" << mine << " here): "
         << units[i].name << (o.done ? ", " : ": FAILED, ") << std::chrono::duration<double>(Clock::now() - t0).count()
         << " s\n";
    if (!o.done) line << prefix << "unit " << i + 1 << " failed: " << o.failure << "\n";
    log << line.str();
    if (group.distributed()) {
      mine_out.add(i).add(std::size_t{o.done ? 1u : 0u});
      mine_out.add_text(o.done ? o.payload : o.failure);
      o.payload.clear();
    }
  }
  if (!group.distributed()) return outcomes;

  // Rank 0 collects every process's outcomes, in unit order.
  const std::vector<std::string> all = group.gather(mine_out.str());
  if (!group.is_root()) return {};
  for (std::size_t r = 0; r < all.size(); ++r) {
    RecordReader in(all[r]);
    while (!in.at_end()) {
      const std::size_t i = in.count();
      const bool done = in.count() == 1;
      UnitOutcome& o = outcomes.at(i);
      o.rank = static_cast<int>(r);
      o.done = done;
      (done ? o.payload : o.failure) = in.text();
    }
  }
  return outcomes;
}

}  // namespace seakeep::io
