#pragma once
// Errors the library returns instead of printing or exiting: the CLI decides
// what to print and which exit code to use.

#include <optional>
#include <string>
#include <utility>
#include <variant>

namespace wisp {

struct Error {
  enum class Kind {
    invalid_input,  // a scene or argument is wrong (CLI exit 2)
    diverged,       // the simulation blew up (CLI exit 3)
    io,             // output could not be written (CLI exit 4)
  };
  Kind kind = Kind::invalid_input;
  std::string where;    // a JSON pointer, "file:line:col" or a path; may be empty
  std::string message;  // what is wrong and what was expected

  // "where: message", or the message alone.
  std::string text() const { return where.empty() ? message : where + ": " + message; }
};

// A value or the Error that prevented it.
template <class T>
class Expected {
 public:
  Expected(T value) : v_(std::move(value)) {}          // NOLINT: implicit by design
  Expected(Error error) : v_(std::move(error)) {}      // NOLINT: implicit by design
  bool ok() const { return v_.index() == 0; }
  explicit operator bool() const { return ok(); }
  T& value() { return std::get<0>(v_); }
  const T& value() const { return std::get<0>(v_); }
  T& operator*() { return value(); }
  const T& operator*() const { return value(); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  const Error& error() const { return std::get<1>(v_); }

 private:
  std::variant<T, Error> v_;
};

// Success or an Error.
using Status = std::optional<Error>;

}  // namespace wisp
