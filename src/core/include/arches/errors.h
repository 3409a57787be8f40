// Error types of the public API. Every message names the parameter (or file and
// key), the offending value and what was expected, so a user can fix the input
// without reading the source.
#pragma once

#include <stdexcept>
#include <string>

namespace arches {

/// A parameter outside its allowed range, of the wrong kind, or not finite.
class InvalidParameter : public std::invalid_argument {
public:
    InvalidParameter(const std::string& parameter, const std::string& value, const std::string& expected)
        : std::invalid_argument("invalid " + parameter + " = " + value + ": expected " + expected),
          parameter_(parameter), value_(value), expected_(expected) {}
    const std::string& parameter() const { return parameter_; }
    const std::string& value() const { return value_; }
    const std::string& expected() const { return expected_; }

private:
    std::string parameter_, value_, expected_;
};

/// The simulation left the model's domain (NaN, runaway overlap). The message
/// names the step and the grain.
class SimulationFault : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Formats a double so that the message shows it exactly (17 significant digits).
std::string format_value(double value);

/// The validators' common checks: each throws InvalidParameter(parameter, value,
/// "a finite number" / "... > 0" / "... >= 0").
void require_finite(const std::string& parameter, double value);
void require_positive(const std::string& parameter, double value);
void require_non_negative(const std::string& parameter, double value);

}  // namespace arches
