#pragma once
// InputError: bad input from a user, naming the field at fault. The CLI prints it as one line
// and exits non-zero; the server maps it to a 4xx JSON body {"error": {code, message, field}}.
#include <stdexcept>
#include <string>

namespace mimic {

class InputError : public std::runtime_error {
 public:
  InputError(std::string field, const std::string& message)
      : std::runtime_error(field.empty() ? message : field + ": " + message),
        field_(std::move(field)),
        message_(message) {}
  const std::string& field() const { return field_; }
  const std::string& reason() const { return message_; }

 private:
  std::string field_;
  std::string message_;
};

}  // namespace mimic
