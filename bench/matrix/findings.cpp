#include "matrix/findings.hpp"

#include <algorithm>
#include <cmath>
#include <set>

namespace texbench {
namespace {

// "relief:form=uniform:view=45" -> "relief:view=45": the group the form belongs to.
std::string withoutForm(const std::string& name) {
  const std::size_t at = name.find(":form=");
  if (at == std::string::npos) return name;
  const std::size_t end = name.find(':', at + 1);
  return name.substr(0, at) + (end == std::string::npos ? "" : name.substr(end));
}

const MatrixRow* rowNamed(const Matrix& m, const std::string& name) {
  for (const MatrixRow& r : m.rows)
    if (r.name == name) return &r;
  return nullptr;
}

Estimate estimateOn(const Finding& f, const Matrix& m, std::size_t k) {
  const MatrixRow* a = rowNamed(m, f.a);
  if (!a) return {};
  if (f.kind == "form") return a->cells[k].ratio;
  const MatrixRow* b = rowNamed(m, f.b);
  if (!b) return {};
  const MatrixCell &ca = a->cells[k], &cb = b->cells[k];
  if (!ca.ok() || !cb.ok()) return {};
  return ratioOfMedians(ca.median_ms, ca.ci_low_ms, ca.ci_high_ms, cb.median_ms, cb.ci_low_ms, cb.ci_high_ms, m.level);
}

// The first renderer's point estimate, or the next one's where the first lacks it: the
// direction a data-led statement takes.
double firstEstimate(const Finding& f, const Matrix& m) {
  for (std::size_t k = 0; k < m.renderers.size(); ++k) {
    const Estimate e = estimateOn(f, m, k);
    if (e.present) return e.value;
  }
  return std::nan("");
}

void addFormFindings(const Matrix& m, std::vector<Finding>& out) {
  for (const MatrixRow& row : m.rows) {
    if (row.group_first.empty()) continue;
    const MatrixRow* first = rowNamed(m, row.group_first);
    const std::string first_form = first ? first->form : "its group's first form";
    Finding f{"form", "thesis", "", row.name, row.group_first, 1, true, {}, {}, {}, {}, {}, ""};
    // The thesis's claim: loop bounds the compiler cannot see (or does not unroll) cost more
    // than the unrolled loop. Other pairs (pom's dynamic count, emboss's passes) follow the data.
    const bool claim = first_form == "unrolled" && (row.form == "uniform" || row.form == "const");
    if (!claim) {
      const double v = firstEstimate(f, m);
      if (std::isnan(v)) continue;
      f.source = "data";
      f.above = v >= 1;
    }
    f.statement = row.form + " is " + (f.above ? "slower" : "faster") + " than " + first_form + " for " +
                  withoutForm(row.name);
    out.push_back(std::move(f));
  }
}

Finding costFinding(const std::string& source, const MatrixRow& a, const MatrixRow& b) {
  return {"order", source, a.name + " costs more than " + b.name, a.name, b.name, 1, true, {}, {}, {}, {}, {}, ""};
}

// The representative of `technique` to hold against `other`: same mesh, texture and view,
// the same tessellation where the suite has it.
const MatrixRow* counterpart(const Matrix& m, const MatrixRow& other, const std::string& technique) {
  const MatrixRow* any = nullptr;
  for (const MatrixRow& r : m.rows) {
    if (!r.ranked || r.technique != technique || r.mesh != other.mesh || r.texture != other.texture ||
        r.view != other.view)
      continue;
    if (r.tessellation == other.tessellation) return &r;
    if (!any) any = &r;
  }
  return any;
}

void addThesisClaims(const Matrix& m, std::vector<Finding>& out, std::set<std::pair<std::string, std::string>>& used) {
  const auto pairUp = [&](const MatrixRow& a, const MatrixRow& b, Finding f) {
    if (!used.insert(std::minmax(a.name, b.name)).second) return;
    out.push_back(std::move(f));
  };
  for (const MatrixRow& row : m.rows) {
    if (!row.ranked) continue;
    if (row.technique == "normal") {
      // "Normal mapping costs little over plain texturing": little taken as under 25% more.
      // A bound, not an order: the pair stays open to the order findings.
      if (const MatrixRow* t = counterpart(m, row, "texture"))
        out.push_back({"within", "thesis", row.name + " costs within 25% of " + t->name, row.name, t->name, 1.25,
                       false, {}, {}, {}, {}, {}, ""});
    }
    if (row.technique == "relief") {
      // "Relief costs far more than the other per-pixel techniques, but not more than displacement."
      for (const char* other : {"bump", "normal", "parallax", "steep", "pom"})
        if (const MatrixRow* o = counterpart(m, row, other)) pairUp(row, *o, costFinding("thesis", row, *o));
      if (const MatrixRow* d = counterpart(m, row, "displacement")) pairUp(*d, row, costFinding("thesis", *d, row));
    }
  }
}

// Neighbours in the first renderer's cost order of the representatives: together they state the
// whole ranking, one testable step at a time.
void addOrderFindings(const Matrix& m, std::vector<Finding>& out, std::set<std::pair<std::string, std::string>>& used) {
  std::vector<const MatrixRow*> ranked;
  for (const MatrixRow& r : m.rows)
    if (r.ranked && r.cells[0].rank > 0) ranked.push_back(&r);
  std::sort(ranked.begin(), ranked.end(),
            [](const MatrixRow* a, const MatrixRow* b) { return a->cells[0].rank > b->cells[0].rank; });
  for (std::size_t i = 0; i + 1 < ranked.size(); ++i) {
    if (!used.insert(std::minmax(ranked[i]->name, ranked[i + 1]->name)).second) continue;
    out.push_back(costFinding("data", *ranked[i], *ranked[i + 1]));
  }
}

}  // namespace

void judgeFinding(Finding& f, const Matrix& m) {
  f.per_renderer.clear();
  f.holds.clear(), f.opposite.clear(), f.unclear.clear(), f.untested.clear();
  for (std::size_t k = 0; k < m.renderers.size(); ++k) {
    const Estimate e = estimateOn(f, m, k);
    f.per_renderer.push_back(e);
    const std::string& label = m.renderers[k].label;
    if (!e.present) {
      f.untested.push_back(label);
    } else if (f.above ? e.low > f.bound : e.high < f.bound) {
      f.holds.push_back(label);
    } else if (f.above ? e.high < f.bound : e.low > f.bound) {
      f.opposite.push_back(label);
    } else {
      f.unclear.push_back(label);
    }
  }
  const std::size_t tested = f.holds.size() + f.opposite.size() + f.unclear.size();
  f.verdict = f.holds.size() == tested && tested >= 2 ? "all" : f.holds.empty() ? "none" : "some";
}

std::vector<Finding> matrixFindings(const Matrix& m) {
  std::vector<Finding> out;
  std::set<std::pair<std::string, std::string>> used;
  addFormFindings(m, out);
  addThesisClaims(m, out, used);
  addOrderFindings(m, out, used);
  for (Finding& f : out) judgeFinding(f, m);
  return out;
}

}  // namespace texbench
