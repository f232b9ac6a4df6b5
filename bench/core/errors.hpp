#pragma once
// The error kinds texbench reports, each with the exit code the CLI gives it. Messages are one
// line a user can act on: what failed and what to try.
#include <stdexcept>
#include <string>
#include <string_view>

namespace texbench {

enum class ExitCode : int {
  ok = 0,
  failure = 1,    // the run itself failed (GL error, broken shader, write failure)
  bad_input = 2,  // bad arguments, or an environment that cannot serve them
  // A verdict was asked for and nothing could be judged (history changes: no point of the
  // window taken; compare: no config measured on both sides): never a pass.
  nothing_judged = 3,
};

// A bad argument or input file: the user can fix the command line.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The environment cannot provide what was asked: no EGL device, no context of the needed
// version. Exit 2 as well: the command cannot be served here as given.
struct EnvironmentError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A file that could not be written while the command ran (a full disk, a directory made
// read-only, a quota): the run itself failed, exit 1. Nothing half-written is left to pass for
// whole (core/atomic_file.hpp, report/csv.hpp). A bad --out given up front is a UsageError.
struct WriteError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A part of texbench itself that is missing or broken where it is needed (the image module,
// textures/image_module.hpp; OSMesa's library for --backend osmesa): the installation failed
// the command, exit 1, and every command that does not need that part runs as ever.
struct ModuleError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A GL failure at run time: a GL error, a KHR_debug message of high severity, an incomplete
// framebuffer.
struct GlError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A shader that fails to compile or link; the message holds the driver's log with file names
// and lines put back.
struct ShaderError : GlError {
  using GlError::GlError;
};

// Joins the lines of a multi-line text with "; " so that it fits the one-line error rule.
std::string oneLine(const std::string& text);
// The first line of a text (a compiler's log: its first error is what a reader needs).
std::string firstLineOf(const std::string& text);

// Where the first byte that does not begin a UTF-8 character is (npos: the text is UTF-8), and
// the length of the character at text[i] (0: none starts there). Reports are JSON, which holds
// UTF-8 only: arguments and suite files are checked with these where they come in.
std::size_t firstNonUtf8(std::string_view text);
std::size_t utf8Length(std::string_view text, std::size_t i);

// A value as an error message quotes it: in single quotes, control characters (a NUL, which
// would end the line a terminal shows) written as \xNN, and at most `cap` characters of it
// followed by "... (N characters)", so that a 5 MB token makes a message one can read. Bytes that
// are not UTF-8 are written as \xNN as well.
std::string quoteValue(std::string_view value, std::size_t cap = 40);

// A number as a message shows it: at most `digits` significant digits, an exponent where it is
// large or small ("1e+308", not std::to_string's 309 digits), "nan" and "inf" as such.
std::string numberText(double value, int digits = 6);

// The whole message as printed: one line (oneLine), control characters escaped, at most `cap`
// characters, the note that says it was cut included (a backstop for a message that quotes
// something long unquoted). kMaxMessage is the whole line on stderr, "texbench: " included.
inline constexpr std::size_t kMaxMessage = 600;
std::string printableMessage(const std::string& message, std::size_t cap = kMaxMessage);

}  // namespace texbench
