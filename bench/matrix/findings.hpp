#pragma once
// The statements a matrix tests on every renderer, and how each is judged. A statement holds
// on a renderer when the interval of its ratio lies wholly on its side of the bound, is
// contradicted (opposite) when wholly on the other side, and is unclear otherwise; a renderer
// that did not measure both configs leaves it untested there. Verdict: "all" (held on every
// renderer that tested it, two at least), "none" (held on none), "some" (the rest).
//
// The statements: every loop form against its paired group's first member (the thesis's claim
// that uniform- and const-bound loops cost more than unrolled ones, fixed in direction; other
// forms in the direction the first renderer measured); the cost order of neighbours in the
// first renderer's ranking of the techniques' representative configs; and the thesis's cost
// claims where the suite has both configs at the same mesh, texture and view (normal mapping
// within 25% of plain texturing; relief above bump, normal, parallax, steep and pom; relief
// below vertex displacement).
#include <vector>

#include "matrix/matrix.hpp"

namespace texbench {

std::vector<Finding> matrixFindings(const Matrix& m);

// Fills per_renderer, the four lists and the verdict of `f` from the matrix.
void judgeFinding(Finding& f, const Matrix& m);

}  // namespace texbench
