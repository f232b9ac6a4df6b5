#include "core/pattern.hpp"

#include <re2/re2.h>

#include "core/errors.hpp"

namespace texbench {

namespace {

// 8 MiB is RE2's default budget; said here so that the limit is ours and documented
// (docs/commands/run.md): a pattern whose automaton needs more is refused, never slow.
constexpr std::int64_t kPatternMemory = 8 << 20;

RE2::Options patternOptions() {
  RE2::Options o;
  o.set_log_errors(false);  // the reason goes into our one-line error, not to stderr
  o.set_max_mem(kPatternMemory);
  return o;
}

}  // namespace

Pattern::Pattern(std::string_view flag, std::string_view pattern)
    : text_(pattern), re_(std::make_unique<re2::RE2>(re2::StringPiece(pattern.data(), pattern.size()),
                                                    patternOptions())) {
  if (!re_->ok()) {
    throw UsageError(std::string(flag) + " " + quoteValue(pattern) + " is not a regular expression (RE2 syntax): " +
                     quoteValue(re_->error(), 120));
  }
}

Pattern::~Pattern() = default;
Pattern::Pattern(Pattern&&) noexcept = default;
Pattern& Pattern::operator=(Pattern&&) noexcept = default;

bool Pattern::search(std::string_view text) const {
  return re2::RE2::PartialMatch(re2::StringPiece(text.data(), text.size()), *re_);
}

}  // namespace texbench
