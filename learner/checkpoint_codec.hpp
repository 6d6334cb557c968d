#pragma once
/// The binary encoding of checkpoint payloads: two visitors over the state declarations
/// (core/math/state_fields.hpp), one that appends a declared struct's fields to a byte string
/// and one that reads them back, so the writer and the reader cannot drift apart.
///
/// Encoding (little-endian, the host's; checkpoint.cpp asserts it), field by field in
/// declaration order, with no padding or tags:
///   bool, std::uint8_t: 1 byte (0 or 1 for bool); int, std::uint32_t, float: 4 bytes;
///   std::int64_t, std::uint64_t, double: 8 bytes;
///   std::string, std::vector of numbers: u64 count, then the bytes / elements;
///   std::vector<std::string>: u64 count, then each string;
///   Eigen matrix or vector: i64 rows, i64 cols, then rows x cols scalars, column-major;
///   nested struct: its fields; list of structs: u64 count, then each; optional struct: u8
///   present (0 or 1), then the struct if present; a config enum: its name, as a string.
/// Formats 1-3 stored every model, learner state and the progress exactly so (the statistics
/// as six raw 8-byte values, which is their declared encoding), so one body reader serves all.

#include <Eigen/Core>
#include <concepts>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "core/config/field_info.hpp"
#include "core/math/state_checks.hpp"
#include "learner/checkpoint_error.hpp"

namespace swarm::learner {

static_assert(sizeof(int) == 4 && sizeof(float) == 4 && sizeof(double) == 8,
              "checkpoints store int and float in 4 bytes, double in 8");

template <typename T>
concept CheckpointNumber = std::is_arithmetic_v<T>;

template <typename T>
concept DenseEigen = std::derived_from<T, Eigen::PlainObjectBase<T>>;

/// Appends a declared struct's fields (VisitFields(s, writer)) in the encoding above.
class ByteWriter {
 public:
  template <typename T, typename F>
  void Field(const T& x, const F&) {
    Put(x);
  }
  /// The config schema (visited for the gate and the shield) passes its FieldInfo braced.
  template <typename T>
  void Field(const T& x, const core::config::FieldInfo& f) {
    Field<T, core::config::FieldInfo>(x, f);
  }
  template <typename S, typename F>
  void Struct(const S& s, const F&) {
    VisitFields(s, *this);
  }
  template <typename S, typename F>
  void StructList(const std::vector<S>& list, const F&) {
    Put(std::uint64_t{list.size()});
    for (const S& s : list) VisitFields(s, *this);
  }
  template <typename S, typename F>
  void Optional(const std::optional<S>& x, const F&) {
    Put(static_cast<std::uint8_t>(x ? 1 : 0));
    if (x) VisitFields(*x, *this);
  }
  /// A config enum (the epistemic gate's fallback) is stored by its name, as YAML names it.
  template <typename E>
  void Enum(const E& x, const core::config::FieldInfo&, const core::config::EnumSpec<E>& spec) {
    Put(std::string(spec.name(x)));
  }

  template <CheckpointNumber T>
  void Put(T x) {
    if constexpr (std::is_same_v<T, bool>) {
      Put(static_cast<std::uint8_t>(x ? 1 : 0));
    } else {
      bytes_.append(reinterpret_cast<const char*>(&x), sizeof(T));
    }
  }
  void Put(const std::string& s) {
    Put(std::uint64_t{s.size()});
    bytes_ += s;
  }
  template <CheckpointNumber T>
  void Put(const std::vector<T>& v) {
    static_assert(!std::is_same_v<T, bool>);
    Put(std::uint64_t{v.size()});
    bytes_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  void Put(const std::vector<std::string>& v) {
    Put(std::uint64_t{v.size()});
    for (const std::string& s : v) Put(s);
  }
  template <DenseEigen M>
  void Put(const M& m) {
    Put(std::int64_t{m.rows()});
    Put(std::int64_t{m.cols()});
    bytes_.append(reinterpret_cast<const char*>(m.data()),
                  static_cast<std::size_t>(m.size()) * sizeof(typename M::Scalar));
  }

  const std::string& Bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

/// Reads what ByteWriter wrote. Every read is bounds-checked, so a truncated or corrupt payload
/// is a CheckpointError naming the file and the field being read ("models[0].posteriors[3].phi_y:
/// ends early"), never a crash or a huge allocation. A field that fails its declared value check
/// (core/math/state_checks.hpp, the wire reader's too) is one as well ("models[0].discount: must
/// be in [0, 1]").
class ByteReader {
 public:
  /// `bytes` must outlive the reader; `file` names it in errors.
  ByteReader(const std::string& bytes, std::string file)
      : bytes_(bytes), file_(std::move(file)) {}
  ByteReader(std::string&& bytes, std::string file) = delete;

  template <typename T, typename F>
  void Field(T& x, const F& f) {
    const Scope scope(this, f.key);
    Get(x);
    if constexpr (std::is_same_v<F, core::math::StateField>) {
      if (core::math::CheckValue(x, f.check) != core::math::Violation::kNone) {
        Fail(core::math::Requirement(f.check));
      }
    }
  }
  template <typename T>
  void Field(T& x, const core::config::FieldInfo& f) {
    Field<T, core::config::FieldInfo>(x, f);
  }
  template <typename S, typename F>
  void Struct(S& s, const F& f) {
    const Scope scope(this, f.key);
    VisitFields(s, *this);
  }
  template <typename S, typename F>
  void StructList(std::vector<S>& list, const F& f) {
    const Scope scope(this, f.key);
    std::uint64_t n = 0;
    Get(n);
    // Every declared struct takes at least one byte, so a count beyond the bytes left is corrupt.
    if (n > Left()) Fail("list of " + std::to_string(n) + " entries is longer than the file");
    list.clear();
    for (std::uint64_t i = 0; i < n; ++i) {
      const Scope entry(this, std::string("[").append(std::to_string(i)).append("]"), false);
      VisitFields(list.emplace_back(), *this);
    }
  }
  template <typename S, typename F>
  void Optional(std::optional<S>& x, const F& f) {
    const Scope scope(this, f.key);
    bool present = false;
    Get(present);
    x.reset();
    if (present) VisitFields(x.emplace(), *this);
  }
  template <typename E>
  void Enum(E& x, const core::config::FieldInfo& f, const core::config::EnumSpec<E>& spec) {
    const Scope scope(this, f.key);
    std::string name;
    Get(name);
    const std::optional<E> value = spec.from_name(name);
    if (!value) Fail("unknown value '" + name + "' (one of " + spec.Names() + ")");
    x = *value;
  }

  template <CheckpointNumber T>
  void Get(T& x) {
    if constexpr (std::is_same_v<T, bool>) {
      std::uint8_t b = 0;
      Get(b);
      if (b > 1) Fail("a flag that is neither 0 nor 1");
      x = b == 1;
    } else {
      Need(sizeof(T));
      std::memcpy(&x, bytes_.data() + at_, sizeof(T));
      at_ += sizeof(T);
    }
  }
  void Get(std::string& s) {
    std::uint64_t n = 0;
    Get(n);
    Need(n);
    s = bytes_.substr(at_, n);
    at_ += n;
  }
  template <CheckpointNumber T>
  void Get(std::vector<T>& v) {
    std::uint64_t n = 0;
    Get(n);
    if (n > Left() / sizeof(T)) Fail("ends early (vector of " + std::to_string(n) + ")");
    v.resize(n);
    std::memcpy(v.data(), bytes_.data() + at_, n * sizeof(T));
    at_ += n * sizeof(T);
  }
  void Get(std::vector<std::string>& v) {
    std::uint64_t n = 0;
    Get(n);
    if (n > Left() / sizeof(std::uint64_t)) Fail("ends early (" + std::to_string(n) + " texts)");
    v.assign(n, std::string());
    for (std::string& s : v) Get(s);
  }
  template <DenseEigen M>
  void Get(M& m) {
    std::int64_t rows = 0;
    std::int64_t cols = 0;
    Get(rows);
    Get(cols);
    using Scalar = typename M::Scalar;
    const bool vector = M::ColsAtCompileTime == 1;
    if (rows < 0 || cols < 0 || (vector && cols != 1)) {
      Fail("corrupt matrix size " + std::to_string(rows) + " x " + std::to_string(cols));
    }
    if (cols > 0 && static_cast<std::uint64_t>(rows) >
                        Left() / sizeof(Scalar) / static_cast<std::uint64_t>(cols)) {
      Fail("ends early (matrix of " + std::to_string(rows) + " x " + std::to_string(cols) + ")");
    }
    m.resize(rows, cols);
    const std::size_t bytes = static_cast<std::size_t>(m.size()) * sizeof(Scalar);
    std::memcpy(m.data(), bytes_.data() + at_, bytes);
    at_ += bytes;
  }

  bool AtEnd() const { return at_ == bytes_.size(); }
  /// Throws CheckpointError "<file>: <field being read>: <what>".
  [[noreturn]] void Fail(const std::string& what) const {
    throw CheckpointError(file_ + ": " + (path_.empty() ? "" : path_ + ": ") + what);
  }

 private:
  // Names the field being read while it is in scope (path_ is "a.b[2].c").
  class Scope {
   public:
    Scope(ByteReader* r, const std::string& key, bool dotted = true)
        : r_(r), size_(r->path_.size()) {
      if (dotted && !r_->path_.empty()) r_->path_ += '.';
      r_->path_ += key;
    }
    ~Scope() { r_->path_.resize(size_); }
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    ByteReader* r_;
    std::size_t size_;
  };

  std::uint64_t Left() const { return bytes_.size() - at_; }
  void Need(std::uint64_t n) const {
    if (n > Left()) Fail("ends early");
  }

  const std::string& bytes_;
  std::string file_;
  std::size_t at_{0};
  std::string path_;
};

/// The bytes of one declared value (its fields in the encoding above).
template <typename S>
std::string EncodeFields(const S& value) {
  ByteWriter w;
  VisitFields(value, w);
  return w.Bytes();
}

}  // namespace swarm::learner
