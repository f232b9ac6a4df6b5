#pragma once
// A user's regular expression (--filter, and every other pattern a user gives), parsed once at
// the edge. RE2, not std::regex: libstdc++'s regex compiles and matches by recursion, so 30,000
// nested parentheses or one 100,000-character name overflowed the stack (issue 28). RE2 parses
// with an explicit stack, matches in time linear in the text with no recursion, and bounds the
// memory a compiled pattern may take, so no pattern and no text can crash or hang a command.
// The syntax is RE2's (https://github.com/google/re2/wiki/Syntax): ECMAScript's everyday subset
// (classes, alternation, repetition, anchors, \d \w \s, (?i)); no back-references or look-around.
#include <memory>
#include <string>
#include <string_view>

namespace re2 {
class RE2;
}

namespace texbench {

class Pattern {
 public:
  // Throws UsageError naming `flag` and the pattern (quoted in part) with RE2's reason.
  Pattern(std::string_view flag, std::string_view pattern);
  ~Pattern();
  Pattern(Pattern&&) noexcept;
  Pattern& operator=(Pattern&&) noexcept;

  // Whether the pattern matches anywhere in `text` (as std::regex_search did).
  bool search(std::string_view text) const;
  const std::string& text() const { return text_; }

 private:
  std::string text_;
  std::unique_ptr<re2::RE2> re_;
};

}  // namespace texbench
