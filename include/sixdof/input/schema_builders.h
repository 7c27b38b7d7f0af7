#pragma once
// Typed builders of schema entries. Only the registry data files include this header: the
// accessors are generated from member-pointer chains, so a key's kind follows its member's
// type at compile time:
//
//   Key<&ProblemSpec::vehicle, &VehicleSpec::mass_kg>("vehicle.mass_kg", "kg", "mass")
//       .Require(kRequired)
//   EnumKey<&kGradients, &OptimizationSpec::solver, &SolverSpec::gradient>(...)
//   ArrayOf<&OptimizationSpec::variables>("variables", VariableSchema(), "one design variable")

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "sixdof/input/schema.h"

namespace sixdof {

namespace schema_detail {

template <class T>
struct MemberOf;
template <class C, class M>
struct MemberOf<M C::*> {
  using Class = C;
  using Type = M;
};

/// The object a member-pointer chain starts from and the member it ends at.
template <auto kFirst, auto... kRest>
struct Chain {
  using Object = typename MemberOf<decltype(kFirst)>::Class;
  static auto& Of(Object& object) { return ((object.*kFirst).*....*kRest); }
  static const auto& Of(const Object& object) { return ((object.*kFirst).*....*kRest); }
  using Member = std::remove_cvref_t<decltype(Of(std::declval<Object&>()))>;
};

/// Conversions between a member type and InputValue.
template <class T>
struct Codec {
  static_assert(sizeof(T) == 0, "a member type the schema builders do not know");
};

template <>
struct Codec<double> {
  static constexpr ValueKind kKind = ValueKind::kNumber;
  static constexpr bool kOptional = false;
  static InputValue Get(double v) { return v; }
  static void Set(double& m, const InputValue& v) { m = std::get<double>(v); }
};
template <>
struct Codec<std::optional<double>> {
  static constexpr ValueKind kKind = ValueKind::kNumber;
  static constexpr bool kOptional = true;
  static InputValue Get(const std::optional<double>& v) {
    return v ? InputValue(*v) : InputValue();
  }
  static void Set(std::optional<double>& m, const InputValue& v) { m = std::get<double>(v); }
};
template <class I>
requires(std::is_integral_v<I> && !std::is_same_v<I, bool>) struct Codec<I> {
  static constexpr ValueKind kKind = ValueKind::kInteger;
  static constexpr bool kOptional = false;
  static InputValue Get(I v) { return static_cast<std::int64_t>(v); }
  static void Set(I& m, const InputValue& v) { m = static_cast<I>(std::get<std::int64_t>(v)); }
};
template <class I>
requires(std::is_integral_v<I> && !std::is_same_v<I, bool>) struct Codec<std::optional<I>> {
  static constexpr ValueKind kKind = ValueKind::kInteger;
  static constexpr bool kOptional = true;
  static InputValue Get(const std::optional<I>& v) {
    return v ? InputValue(static_cast<std::int64_t>(*v)) : InputValue();
  }
  static void Set(std::optional<I>& m, const InputValue& v) {
    m = static_cast<I>(std::get<std::int64_t>(v));
  }
};
template <>
struct Codec<std::optional<std::string>> {
  static constexpr ValueKind kKind = ValueKind::kString;
  static constexpr bool kOptional = true;
  static InputValue Get(const std::optional<std::string>& v) { return v ? InputValue(*v) : InputValue(); }
  static void Set(std::optional<std::string>& m, const InputValue& v) { m = std::get<std::string>(v); }
};
template <>
struct Codec<std::optional<bool>> {
  static constexpr ValueKind kKind = ValueKind::kBool;
  static constexpr bool kOptional = true;
  static InputValue Get(const std::optional<bool>& v) { return v ? InputValue(*v) : InputValue(); }
  static void Set(std::optional<bool>& m, const InputValue& v) { m = std::get<bool>(v); }
};
template <class T, ValueKind kValueKind>
struct PlainCodec {
  static constexpr ValueKind kKind = kValueKind;
  static constexpr bool kOptional = false;
  static InputValue Get(const T& v) { return v; }
  static void Set(T& m, const InputValue& v) { m = std::get<T>(v); }
};
template <>
struct Codec<bool> : PlainCodec<bool, ValueKind::kBool> {};
template <>
struct Codec<std::string> : PlainCodec<std::string, ValueKind::kString> {};
template <>
struct Codec<std::vector<double>> : PlainCodec<std::vector<double>, ValueKind::kNumberList> {};
template <>
struct Codec<std::vector<std::string>>
    : PlainCodec<std::vector<std::string>, ValueKind::kStringList> {};
template <>
struct Codec<std::vector<std::vector<double>>>
    : PlainCodec<std::vector<std::vector<double>>, ValueKind::kMatrix> {};

template <class T>
constexpr std::int64_t IntegerMin() {
  if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
    return static_cast<std::int64_t>(std::numeric_limits<T>::min());
  } else {
    return std::numeric_limits<std::int64_t>::min();
  }
}
template <class T>
constexpr std::int64_t IntegerMax() {
  if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool> &&
                sizeof(T) < sizeof(std::int64_t)) {
    return static_cast<std::int64_t>(std::numeric_limits<T>::max());
  } else {
    return std::numeric_limits<std::int64_t>::max();
  }
}
template <class T>
struct Unwrap {
  using Type = T;
};
template <class T>
struct Unwrap<std::optional<T>> {
  using Type = T;
};

template <auto... kChain>
InputValue GetMember(const void* object) {
  using C = Chain<kChain...>;
  return Codec<typename C::Member>::Get(C::Of(*static_cast<const typename C::Object*>(object)));
}

template <auto... kChain>
std::string SetMember(void* object, const InputValue& value) {
  using C = Chain<kChain...>;
  Codec<typename C::Member>::Set(C::Of(*static_cast<typename C::Object*>(object)), value);
  return "";
}

/// An enum member named by a table of {name, value} pairs (kNames points to a static array).
template <auto kNames, auto... kChain>
InputValue GetEnum(const void* object) {
  using C = Chain<kChain...>;
  const auto current = C::Of(*static_cast<const typename C::Object*>(object));
  for (const auto& [name, value] : *kNames) {
    if (value == current) return std::string(name);
  }
  return std::string();
}

template <auto kNames, auto... kChain>
std::string SetEnum(void* object, const InputValue& value) {
  using C = Chain<kChain...>;
  for (const auto& [name, member] : *kNames) {
    if (name == std::get<std::string>(value)) {
      C::Of(*static_cast<typename C::Object*>(object)) = member;
      return "";
    }
  }
  return "a known name";
}

template <auto... kChain>
void* AppendItem(void* object) {
  using C = Chain<kChain...>;
  auto& items = C::Of(*static_cast<typename C::Object*>(object));
  return &items.emplace_back();
}
template <auto... kChain>
std::size_t ItemCount(const void* object) {
  using C = Chain<kChain...>;
  return C::Of(*static_cast<const typename C::Object*>(object)).size();
}
template <auto... kChain>
const void* ItemAt(const void* object, std::size_t index) {
  using C = Chain<kChain...>;
  return &C::Of(*static_cast<const typename C::Object*>(object))[index];
}

template <auto... kChain>
void* OpenMember(void* object, const SchemaTable&, ReadScope&) {
  using C = Chain<kChain...>;
  return &C::Of(*static_cast<typename C::Object*>(object));
}
template <auto... kChain>
const void* ViewMember(const void* object, const SchemaTable&) {
  using C = Chain<kChain...>;
  return &C::Of(*static_cast<const typename C::Object*>(object));
}

inline SchemaTable TableOf(std::string path, TableKind kind, const Schema& schema,
                           std::string_view doc) {
  SchemaTable table;
  table.path = std::move(path);
  table.kind = kind;
  table.doc = doc;
  table.schema = &schema;
  return table;
}

}  // namespace schema_detail

/// A key for the member at the end of a member-pointer chain.
template <auto... kChain>
SchemaKey Key(std::string path, std::string_view unit, std::string_view doc) {
  using Member = typename schema_detail::Chain<kChain...>::Member;
  using Codec = schema_detail::Codec<Member>;
  using Plain = typename schema_detail::Unwrap<Member>::Type;
  SchemaKey key;
  key.path = std::move(path);
  key.rule.kind = Codec::kKind;
  key.rule.unit = unit;
  key.rule.integer_min = schema_detail::IntegerMin<Plain>();
  key.rule.integer_max = schema_detail::IntegerMax<Plain>();
  key.optional = Codec::kOptional;
  key.doc = doc;
  key.get = &schema_detail::GetMember<kChain...>;
  key.set = &schema_detail::SetMember<kChain...>;
  return key;
}

/// A string key for an enum member; kNames points to a static array of {name, value} pairs,
/// whose names are the allowed strings.
template <auto kNames, auto... kChain>
SchemaKey EnumKey(std::string path, std::string_view doc) {
  SchemaKey key;
  key.path = std::move(path);
  key.rule.kind = ValueKind::kString;
  for (const auto& entry : *kNames) key.rule.allowed.push_back(entry.first);
  key.doc = doc;
  key.get = &schema_detail::GetEnum<kNames, kChain...>;
  key.set = &schema_detail::SetEnum<kNames, kChain...>;
  return key;
}

/// A key with its own accessors (a value stored in another form, or in several members).
inline SchemaKey CustomKey(std::string path, ValueRule rule, std::string_view doc,
                           InputValue (*get)(const void*),
                           std::string (*set)(void*, const InputValue&)) {
  SchemaKey key;
  key.path = std::move(path);
  key.rule = std::move(rule);
  key.doc = doc;
  key.get = get;
  key.set = set;
  return key;
}

/// An array of tables [[path]] for a std::vector member, each element read by `item`.
template <auto... kChain>
SchemaTable ArrayOf(std::string path, const Schema& item, std::string_view doc) {
  SchemaTable table = schema_detail::TableOf(std::move(path), TableKind::kArray, item, doc);
  table.append = &schema_detail::AppendItem<kChain...>;
  table.size = &schema_detail::ItemCount<kChain...>;
  table.item = &schema_detail::ItemAt<kChain...>;
  return table;
}

/// A sub-table [path] whose keys (`schema`) are those of a member struct.
template <auto... kChain>
SchemaTable SectionOf(std::string path, const Schema& schema, std::string_view doc) {
  SchemaTable table = schema_detail::TableOf(std::move(path), TableKind::kSection, schema, doc);
  table.open = &schema_detail::OpenMember<kChain...>;
  table.view = &schema_detail::ViewMember<kChain...>;
  return table;
}

/// The spec struct behind an accessor's void*.
template <class T>
T& As(void* object) {
  return *static_cast<T*>(object);
}
template <class T>
const T& As(const void* object) {
  return *static_cast<const T*>(object);
}

/// A string rule: `allowed` values (empty: any), and a description for messages ("a metric
/// name") instead of "a string".
inline ValueRule StringRule(std::vector<std::string_view> allowed = {},
                            std::string_view description = "") {
  ValueRule rule;
  rule.kind = ValueKind::kString;
  rule.allowed = std::move(allowed);
  rule.description = description;
  return rule;
}

/// A subtree [path.*] of another file kind (`schema`) held by a member: written and compared
/// through that schema; `read` gets its table (to read it now, or keep it for the loader).
template <auto... kChain>
SchemaTable SubtreeOf(std::string path, const Schema& schema, std::string_view doc,
                      void (*read)(void*, const InputNode&, ReadScope&)) {
  SchemaTable table = schema_detail::TableOf(std::move(path), TableKind::kSubtree, schema, doc);
  table.view = &schema_detail::ViewMember<kChain...>;
  table.read = read;
  return table;
}

/// Schema::defaults of a type: a static default-constructed object.
template <class T>
const void* DefaultsOf() {
  static const T value{};
  return &value;
}

/// A schema for objects of type T (its defaults a default-constructed T).
template <class T>
Schema SchemaOf(std::string_view name, std::vector<SchemaKey> keys,
                std::vector<SchemaTable> tables = {}, void (*finish)(void*, ReadScope&) = nullptr) {
  Schema schema;
  schema.name = name;
  schema.keys = std::move(keys);
  schema.tables = std::move(tables);
  schema.finish = finish;
  schema.defaults = &DefaultsOf<T>;
  return schema;
}

/// A Requirement predicate from a typed one.
template <class T, bool (*kPredicate)(const T&)>
bool RequirementOf(const void* object) {
  return kPredicate(*static_cast<const T*>(object));
}

/// Always required.
inline bool AlwaysRequired(const void*) { return true; }
inline constexpr Requirement kRequired{&AlwaysRequired, ""};

}  // namespace sixdof
