#pragma once
/// The vocabulary of the persistent-state declarations: what is declared once for every field of a
/// state struct that is saved or sent (a model snapshot, a learner's state, its progress). The
/// declarations themselves are one `VisitFields(Struct&, Visitor&)` per struct, next to the struct
/// (core/math/math_state_fields.hpp, core/learning/*_fields.hpp, learner/*_fields.hpp, and the
/// checkpoint header's in learner/checkpoint_header.hpp), written like the config schema's
/// (core/config/field_info.hpp): the checkpoint writer and reader (learner/checkpoint_codec.hpp)
/// and the resume fingerprint (learner/checkpoint_fingerprint.hpp) are visitors over them, so a
/// field exists in every format once it is declared.
///
/// A declaration lists every member, in the order the binary formats store them. A visitor V
/// provides, for a member `x` (const or not) and its descriptor `f` (a StateField; a HeaderField
/// in the checkpoint header; a config FieldInfo when a config struct is visited through its
/// schema; each has `key`):
///   v.Field(x, f)       numbers (bool, std::uint8_t, int, std::uint32_t, std::int64_t,
///                       std::uint64_t, float, double), std::string, std::vector of numbers or
///                       strings, dense Eigen matrices and vectors
///   v.Struct(x, f)      a nested struct with its own VisitFields
///   v.StructList(x, f)  a std::vector of such structs
///   v.Optional(x, f)    a std::optional of such a struct
/// (config structs also call v.Enum(x, f, spec); no state declaration uses it.)

#include <concepts>
#include <cstdint>
#include <type_traits>

namespace swarm::core::math {

/// True when T is U or const U: each VisitFields serves readers (const) and writers alike.
template <typename T, typename U>
concept StateOf = std::same_as<std::remove_const_t<T>, U>;

/// What a value read from outside the process (a checkpoint file, a wire sample) must satisfy
/// before anything is built from it. Every reader applies it (core/math/state_checks.hpp): the
/// checkpoint reader (learner/checkpoint_codec.hpp) and the wire reader
/// (idl/policy_wire_codec.hpp). Sizes are not a value check: each reader compares them with what it
/// knows (the file's header, the run's shape).
enum class ValueCheck : std::uint8_t {
  kNone,            ///< any value
  kFinite,          ///< every element finite
  kNonNegative,     ///< every element finite (if floating) and >= 0: counts, sums of squares
  kUnitInterval,    ///< finite and in [0, 1]: a discount
  kPositive,        ///< finite and > 0: a prior's parameters
  kCholeskyFactor,  ///< a square factor L of a precision L L^T: every entry finite, diagonal > 0
};

/// What is declared once for one member of a state struct: its key (the member's name), which
/// names the member in messages ("models[0].posteriors[3].phi_y: ends early"), and the check
/// every reader applies to it.
struct StateField {
  const char* key;
  ValueCheck check{ValueCheck::kNone};
};

}  // namespace swarm::core::math
