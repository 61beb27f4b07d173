#pragma once
// An optional value kept on the heap, with std::optional's interface: for the large members
// most instructions lack (a placement modifier is about 340 bytes; an instruction without one
// is a few tens), so that every instruction of a long score is not as large as its largest
// possible one (docs/performance.md, "Memory of long runs"). std::indirect (C++26) is the
// standard form of it; neither the standard library of this toolchain nor a Debian library
// offers a copyable owning box, hence these few lines.
#include <memory>
#include <optional>
#include <utility>

namespace labansim::messages {

/// Holds a T or nothing. Copying copies the value (value semantics, as std::optional);
/// comparison compares values, and nothing equals nothing.
template <class T>
class OptionalBox {
 public:
  OptionalBox() = default;
  OptionalBox(std::nullopt_t) {}  // NOLINT(google-explicit-constructor): as std::optional
  OptionalBox(T value)            // NOLINT(google-explicit-constructor): as std::optional
      : value_(std::make_unique<T>(std::move(value))) {}
  OptionalBox(std::optional<T> value)  // NOLINT(google-explicit-constructor)
      : value_(value ? std::make_unique<T>(std::move(*value)) : nullptr) {}
  OptionalBox(const OptionalBox& o) : value_(o.value_ ? std::make_unique<T>(*o.value_) : nullptr) {}
  OptionalBox(OptionalBox&&) noexcept = default;
  OptionalBox& operator=(const OptionalBox& o) {
    if (this != &o) value_ = o.value_ ? std::make_unique<T>(*o.value_) : nullptr;
    return *this;
  }
  OptionalBox& operator=(OptionalBox&&) noexcept = default;
  ~OptionalBox() = default;

  bool has_value() const { return value_ != nullptr; }
  explicit operator bool() const { return has_value(); }
  /// The value; calling these without one is undefined, as for std::optional.
  const T& operator*() const { return *value_; }
  T& operator*() { return *value_; }
  const T* operator->() const { return value_.get(); }
  T* operator->() { return value_.get(); }
  /// The value, or std::bad_optional_access without one.
  const T& value() const {
    if (!value_) throw std::bad_optional_access();
    return *value_;
  }
  void reset() { value_.reset(); }
  template <class... Args>
  T& emplace(Args&&... args) {
    value_ = std::make_unique<T>(std::forward<Args>(args)...);
    return *value_;
  }
  /// The value as a std::optional (a copy).
  std::optional<T> optional() const { return value_ ? std::optional<T>(*value_) : std::nullopt; }

  friend bool operator==(const OptionalBox& a, const OptionalBox& b) {
    if (!a.value_ || !b.value_) return !a.value_ && !b.value_;
    return *a.value_ == *b.value_;
  }
  friend bool operator==(const OptionalBox& a, std::nullopt_t) { return !a.value_; }

 private:
  std::unique_ptr<T> value_;
};

}  // namespace labansim::messages
