// The RAII template with a counting deleter: ownership rules checked without GL.
#include <gtest/gtest.h>

#include <type_traits>
#include <vector>

#include "gl/handles.hpp"

namespace texbench {
namespace {

std::vector<GLuint>& destroyed() {
  static std::vector<GLuint> ids;  // test-only record of destroy calls
  return ids;
}

struct CountingTraits {
  static void destroy(GLuint id) noexcept { destroyed().push_back(id); }
};
using Counted = GlHandle<CountingTraits>;

class HandleTest : public ::testing::Test {
 protected:
  void SetUp() override { destroyed().clear(); }
};

}  // namespace

TEST_F(HandleTest, IsMoveOnlyAndNothrowMovable) {
  static_assert(!std::is_copy_constructible_v<Buffer>);
  static_assert(!std::is_copy_assignable_v<Program>);
  static_assert(std::is_nothrow_move_constructible_v<Texture>);
  static_assert(std::is_nothrow_move_assignable_v<Query>);
}

TEST_F(HandleTest, DestroysItsNameExactlyOnce) {
  {
    Counted h(7);
    EXPECT_EQ(h.id(), 7u);
  }
  EXPECT_EQ(destroyed(), std::vector<GLuint>{7});
}

TEST_F(HandleTest, EmptyHandleDestroysNothing) {
  {
    Counted h;
    EXPECT_FALSE(h);
  }
  EXPECT_TRUE(destroyed().empty());
}

TEST_F(HandleTest, MoveTransfersOwnership) {
  {
    Counted a(3);
    Counted b(std::move(a));
    EXPECT_EQ(a.id(), 0u);  // NOLINT(bugprone-use-after-move): the moved-from state is the point
    EXPECT_EQ(b.id(), 3u);
  }
  EXPECT_EQ(destroyed(), std::vector<GLuint>{3});
}

TEST_F(HandleTest, MoveAssignmentFreesTheOldName) {
  Counted a(1);
  Counted b(2);
  b = std::move(a);
  EXPECT_EQ(destroyed(), std::vector<GLuint>{2});
  EXPECT_EQ(b.id(), 1u);
  b.reset();
  EXPECT_EQ(destroyed(), (std::vector<GLuint>{2, 1}));
  b.reset();  // idempotent
  EXPECT_EQ(destroyed().size(), 2u);
}

}  // namespace texbench
