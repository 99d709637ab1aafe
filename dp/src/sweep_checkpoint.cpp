#include "detail/sweep_checkpoint.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <span>
#include <string_view>
#include <utility>
#include <vector>

#include "dpem/base/atomic_file.hpp"

namespace dpem::dp::detail {

namespace {

constexpr char kMagic[8] = {'D', 'P', 'E', 'M', 'C', 'K', '0', '1'};
constexpr uint64_t kFnvOffset = 14695981039346656037ull;
constexpr uint64_t kFnvPrime = 1099511628211ull;

uint64_t Fnv(uint64_t hash, const void* data, std::size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) hash = (hash ^ p[i]) * kFnvPrime;
  return hash;
}

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

// Hashes what it writes; remembers the first failure instead of checking every call.
class Writer {
 public:
  explicit Writer(std::FILE* f) : f_(f) {}
  void Bytes(const void* p, std::size_t n) {
    hash_ = Fnv(hash_, p, n);
    if (ok_ && n > 0 && std::fwrite(p, 1, n, f_) != n) ok_ = false;
  }
  template <class T>
  void Value(const T& v) {
    Bytes(&v, sizeof v);
  }
  template <class T>
  void Vector(const std::vector<T>& v) {
    Value(static_cast<int64_t>(v.size()));
    Bytes(v.data(), v.size() * sizeof(T));
  }
  uint64_t hash() const { return hash_; }
  bool ok() const { return ok_; }

 private:
  std::FILE* f_;
  uint64_t hash_ = kFnvOffset;
  bool ok_ = true;
};

class Reader {
 public:
  Reader(std::FILE* f, const std::string& path) : f_(f), path_(path) {}
  void Bytes(void* p, std::size_t n) {
    if (n > 0 && std::fread(p, 1, n, f_) != n) Refuse("the file ends early (truncated)");
    hash_ = Fnv(hash_, p, n);
  }
  template <class T>
  T Value() {
    T v{};
    Bytes(&v, sizeof v);
    return v;
  }
  template <class T>
  void Vector(std::vector<T>& v) {
    if (Value<int64_t>() != static_cast<int64_t>(v.size())) Refuse("a table has another size");
    Bytes(v.data(), v.size() * sizeof(T));
  }
  uint64_t hash() const { return hash_; }
  bool AtEnd() { return std::fgetc(f_) == EOF; }
  [[noreturn]] void Refuse(const std::string& why) const {
    throw CheckpointRefused("checkpoint " + path_ + ": " + why);
  }

 private:
  std::FILE* f_;
  const std::string& path_;
  uint64_t hash_ = kFnvOffset;
};

// The fingerprint's accumulator: sizes go in before contents, so that no two layouts collide.
class Fingerprint {
 public:
  void Bytes(const void* p, std::size_t n) { hash_ = Fnv(hash_, p, n); }
  template <class T>
  void Value(const T& v) {
    Bytes(&v, sizeof v);
  }
  void Text(std::string_view s) {
    Value(s.size());
    Bytes(s.data(), s.size());
  }
  void Doubles(std::span<const double> v) {
    Value(v.size());
    Bytes(v.data(), v.size() * sizeof(double));
  }
  uint64_t hash() const { return hash_; }

 private:
  uint64_t hash_ = kFnvOffset;
};

// Every vector of the lines, in the file's order (the writer's and the reader's one list).
template <class Lines, class F>
void EachLineVector(Lines& l, F&& f) {
  f(l.lower);
  f(l.upper);
  f(l.lower_active);
  f(l.upper_active);
  f(l.lower_cost);
  f(l.upper_cost);
  f(l.lower_input);
  f(l.upper_input);
}

// The stored rows of J (and V): every stage from k on, or stage k alone.
int StoredRows(const StageTables& tables, int num_stages, int k) {
  return tables.stores_every_stage() ? num_stages - k + 1 : 1;
}

}  // namespace

uint64_t SweepFingerprint(const Problem& problem, const Options& options, bool store_tables) {
  Fingerprint f;
  f.Text(options.checkpoint.run_key);
  f.Value(problem.num_stages);
  f.Value(problem.h);
  f.Value(problem.grid.dims());
  for (int i = 0; i < problem.grid.dims(); ++i) {
    f.Text(problem.grid.name(i));
    f.Doubles(problem.grid.axis(i).points());
  }
  f.Value(problem.inputs.dims());
  for (const Input& in : problem.inputs.inputs()) {
    f.Text(in.name);
    f.Value(in.discrete);
    f.Doubles(in.values.points());
  }
  const auto matrix = [&f](const auto& m) {
    f.Value(static_cast<int64_t>(m.rows()));
    f.Value(static_cast<int64_t>(m.cols()));
    f.Bytes(m.data(), static_cast<std::size_t>(m.size()) * sizeof(double));
  };
  matrix(problem.exogenous);
  for (const std::string& name : problem.exogenous_names) f.Text(name);
  matrix(problem.state_lower);
  matrix(problem.state_upper);
  matrix(problem.input_lower);
  matrix(problem.input_upper);
  matrix(problem.terminal_cost_table);
  matrix(problem.final_lower);
  matrix(problem.final_upper);
  f.Value(problem.bound_tolerance);
  f.Value(static_cast<bool>(problem.terminal_cost));
  // The options that change what the sweep computes (threads, blocks and fast paths do not).
  f.Value(static_cast<int>(options.interpolation));
  f.Value(options.infeasible_cost);
  f.Value(static_cast<int>(options.boundary));
  f.Value(options.line_tolerance);
  f.Value(options.line_max_iterations);
  f.Value(options.respace_between_lines);
  f.Value(static_cast<int>(options.final_constraint));
  f.Value(options.maximize);
  f.Value(store_tables);
  return f.hash();
}

SweepCheckpoint::SweepCheckpoint(const Problem& problem, const Options& options, bool store_tables)
    : problem_(problem), options_(options.checkpoint), store_(store_tables) {
  if (enabled()) fingerprint_ = SweepFingerprint(problem, options, store_tables);
}

bool SweepCheckpoint::Due(int k) const {
  if (!enabled() || k < 1) return false;
  if ((problem_.num_stages - k) % options_.every_stages == 0) return true;
  return options_.save_now && options_.save_now();
}

void SweepCheckpoint::Save(const SweepCounters& c, StageTables& tables) {
  const std::string& path = options_.path;
  const std::string temp = base::TemporaryNameFor(path).string();
  const auto fail = [&](const std::string& what) {
    const std::string reason = std::strerror(errno);
    std::remove(temp.c_str());
    throw CheckpointError("checkpoint " + path + ": cannot " + what + " " + temp + ": " + reason);
  };
  errno = 0;
  File file(std::fopen(temp.c_str(), "wb"));
  if (!file) fail("create");
  const int n = problem_.num_stages;
  const int64_t nodes = problem_.grid.num_nodes();
  const int k = c.done_stage;
  Writer w(file.get());
  w.Bytes(kMagic, sizeof kMagic);
  w.Value(fingerprint_);
  w.Value(n);
  w.Value(nodes);
  w.Value(static_cast<uint8_t>(store_));
  w.Value(static_cast<uint8_t>(tables.level_set()));
  w.Value(static_cast<uint8_t>(tables.lines() != nullptr));
  w.Value(k);
  w.Value(c.unreachable_stage);
  w.Value(c.pairs);
  w.Value(c.line_pairs);
  w.Value(c.line_points);
  const std::span<const uint8_t> policy = std::as_const(tables.policy()).StageBytes(k, n);
  w.Bytes(policy.data(), policy.size());
  const auto rows = static_cast<std::size_t>(StoredRows(tables, n, k) * nodes);
  w.Bytes(tables.table(k), rows * sizeof(double));
  if (tables.level_set()) w.Bytes(tables.level(k), rows * sizeof(double));
  if (const BoundaryLines* lines = tables.lines()) {
    EachLineVector(*lines, [&w](auto& vector) { w.Vector(vector); });
  }
  const uint64_t hash = w.hash();
  w.Value(hash);
  if (!w.ok() || std::fflush(file.get()) != 0) fail("write");
  // On disk before the rename, so that a crash of the machine cannot leave a renamed empty file.
  if (::fsync(::fileno(file.get())) != 0) fail("flush");
  std::FILE* raw = file.release();
  if (std::fclose(raw) != 0) fail("close");
  if (std::rename(temp.c_str(), path.c_str()) != 0) fail("rename");
  ++written_;
}

SweepCounters SweepCheckpoint::Restore(StageTables& tables) const {
  SweepCounters c;
  const std::string& path = options_.path;
  if (!options_.resume) return c;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return c;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw CheckpointRefused("checkpoint " + path + ": is not a regular file");
  }
  File file(std::fopen(path.c_str(), "rb"));
  if (!file) {
    throw CheckpointRefused("checkpoint " + path + ": cannot open: " + std::strerror(errno));
  }
  Reader r(file.get(), path);
  // First the whole file against its checksum, so that damage is told apart from a checkpoint of
  // another problem, and nothing is read into the tables from a damaged file.
  const auto size = static_cast<std::size_t>(std::filesystem::file_size(path, ec));
  char magic[sizeof kMagic] = {};
  const std::size_t head = std::fread(magic, 1, sizeof magic, file.get());
  if (head != sizeof magic || std::memcmp(magic, kMagic, sizeof kMagic) != 0) {
    r.Refuse("not a dpem checkpoint (or one of another version)");
  }
  {
    uint64_t hash = Fnv(kFnvOffset, magic, sizeof magic);
    std::vector<unsigned char> chunk(1 << 16);
    std::size_t left = size >= sizeof magic + 8 ? size - sizeof magic - 8 : 0;
    while (left > 0) {
      const std::size_t n = std::fread(chunk.data(), 1, std::min(left, chunk.size()), file.get());
      if (n == 0) break;
      hash = Fnv(hash, chunk.data(), n);
      left -= n;
    }
    uint64_t stored = 0;
    if (size < sizeof magic + 8 || left > 0 ||
        std::fread(&stored, sizeof stored, 1, file.get()) != 1 || stored != hash) {
      r.Refuse("damaged or truncated (its checksum does not match)");
    }
  }
  std::rewind(file.get());
  r.Bytes(magic, sizeof magic);
  const int n = problem_.num_stages;
  const int64_t nodes = problem_.grid.num_nodes();
  if (r.Value<uint64_t>() != fingerprint_ || r.Value<int>() != n || r.Value<int64_t>() != nodes ||
      r.Value<uint8_t>() != static_cast<uint8_t>(store_) ||
      r.Value<uint8_t>() != static_cast<uint8_t>(tables.level_set()) ||
      r.Value<uint8_t>() != static_cast<uint8_t>(tables.lines() != nullptr)) {
    r.Refuse(
        "written for another problem or other options (grids, stages, cycle, parameters, "
        "boundary, interpolation or forward mode differ); remove it or use another "
        "checkpoint folder to start afresh");
  }
  c.done_stage = r.Value<int>();
  if (c.done_stage < 1 || c.done_stage >= n) r.Refuse("its stage is out of range");
  c.unreachable_stage = r.Value<int>();
  c.pairs = r.Value<int64_t>();
  c.line_pairs = r.Value<int64_t>();
  c.line_points = r.Value<int64_t>();
  const int k = c.done_stage;
  const std::span<uint8_t> policy = tables.policy().StageBytes(k, n);
  r.Bytes(policy.data(), policy.size());
  const auto rows = static_cast<std::size_t>(StoredRows(tables, n, k) * nodes);
  r.Bytes(tables.table(k), rows * sizeof(double));
  if (tables.level_set()) r.Bytes(tables.level(k), rows * sizeof(double));
  if (BoundaryLines* lines = tables.lines()) {
    EachLineVector(*lines, [&r](auto& vector) { r.Vector(vector); });
  }
  const uint64_t hash = r.hash();
  if (r.Value<uint64_t>() != hash || !r.AtEnd()) {
    r.Refuse("damaged or truncated (its checksum does not match)");
  }
  return c;
}

}  // namespace dpem::dp::detail
