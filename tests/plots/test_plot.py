"""scripts/plot on a recorded run (tests/data/runs/fixture, written by texbench run): every plot
drawn, non-empty and of the expected size; index.html references each plot and holds every
config's row; the two-run page marks a known regression; bad inputs exit 2 with one line.

Run: /usr/bin/python3 -m unittest tests/plots/test_plot.py (ctest does, label `plots`).
"""
import csv
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

import matplotlib.image

import run_edits

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
PLOT = os.path.join(ROOT, "scripts", "plot")
FIXTURE = os.path.join(ROOT, "tests", "data", "runs", "fixture")
MATRIX_FIXTURE = os.path.join(ROOT, "tests", "data", "matrix", "fixture")
MATRIX_PLOTS = ["ranks", "relative", "form_ratios"]
# Committed compile runs (reports/baselines/compile/*/HOW.md): no drm-shim is needed to draw them.
COMPILE_QUICK = os.path.join(ROOT, "reports", "baselines", "compile", "quick")
COMPILE_STEPS = os.path.join(ROOT, "reports", "baselines", "compile", "steps")
COMPILE_PLOTS = ["compile_instructions", "compile_cycles", "compile_estimate"]
# A frontier dir texbench frontier wrote (tests/data/frontier/HOW.md): a run and three compile targets.
FRONTIER_FIXTURE = os.path.join(ROOT, "tests", "data", "frontier", "fixture")
PLOTS = ["techniques", "triangles", "steps", "ratios", "unrolling", "views", "view_grid", "fidelity"]


def plot(*args):
    return subprocess.run([sys.executable, PLOT, *args], capture_output=True, text=True, timeout=300)


class Plot(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp(prefix="texbench-plot-")

    def tearDown(self):
        shutil.rmtree(self.tmp)

    def copy_fixture(self, name):
        dest = os.path.join(self.tmp, name)
        shutil.copytree(FIXTURE, dest)
        return dest

    def assert_bad(self, result, needle):
        self.assertEqual(result.returncode, 2, result.stderr)
        lines = result.stderr.strip().splitlines()
        self.assertEqual(len(lines), 1, result.stderr)
        self.assertTrue(lines[0].startswith("plot: "), lines[0])
        self.assertIn(needle, lines[0])

    def test_every_plot_and_the_page(self):
        run = self.copy_fixture("run")
        r = plot(run, "--format", "both")
        self.assertEqual(r.returncode, 0, r.stderr)
        out = os.path.join(run, "plots")
        with open(os.path.join(out, "index.html")) as f:
            page = f.read()
        for stem in PLOTS:
            png = os.path.join(out, stem + ".png")
            self.assertGreater(os.path.getsize(png), 10000, stem)
            self.assertGreater(os.path.getsize(os.path.join(out, stem + ".svg")), 10000, stem)
            height, width = matplotlib.image.imread(png).shape[:2]
            self.assertEqual(width, 1000, stem)
            self.assertGreaterEqual(height, 600, stem)
            self.assertIn(f'src="{stem}.png"', page)
        with open(os.path.join(FIXTURE, "results.csv"), newline="") as f:
            names = [row["name"] for row in csv.DictReader(f)]
        for name in names:
            self.assertIn(f'<td class="name">{name}</td>', page.replace("&quot;", '"'), name)
        self.assertIn("llvmpipe", page)
        # The first screen's facts, and the clock's verdict in words: this run's queries were untrusted.
        for label in ("Renderer", "Clock", "Size", "Suite", "Date", "texbench", "Load", "Time", "Command"):
            self.assertIn(f"<b>{label}</b>", page, label)
        self.assertIn("judged <span class=\"warn\"", page)
        self.assertIn("How to read this", page)
        self.assertNotIn("http", page.replace("http-equiv", ""), "no network references")

    def test_matrix_page(self):
        matrix = os.path.join(self.tmp, "matrix")
        shutil.copytree(MATRIX_FIXTURE, matrix)
        r = plot(matrix)
        self.assertEqual(r.returncode, 0, r.stderr)
        out = os.path.join(matrix, "plots")
        with open(os.path.join(out, "index.html")) as f:
            page = f.read().replace("&quot;", '"').replace("&#x27;", "'")
        for stem in MATRIX_PLOTS:
            png = os.path.join(out, stem + ".png")
            self.assertGreater(os.path.getsize(png), 10000, stem)
            self.assertEqual(matplotlib.image.imread(png).shape[1], 1000, stem)
            self.assertIn(f'src="{stem}.png"', page)
        with open(os.path.join(MATRIX_FIXTURE, "matrix.json")) as f:
            doc = json.load(f)
        for finding in doc["findings"]:
            self.assertIn(finding["statement"], page)
        for renderer in doc["renderers"]:
            self.assertIn(renderer["label"], page)
        self.assertIn('<th data-type="num">kendall_tau</th>', page)
        self.assertNotIn("http", page.replace("http-equiv", ""), "no network references")

    def test_matrix_without_its_keys_is_refused(self):
        matrix = os.path.join(self.tmp, "broken")
        os.makedirs(matrix)
        with open(os.path.join(matrix, "matrix.json"), "w") as f:
            json.dump({"schema_version": 1, "renderers": []}, f)
        self.assert_bad(plot(matrix), "lacks")

    def test_compile_page(self):
        out = os.path.join(self.tmp, "compile")
        r = plot(COMPILE_STEPS, "--out", out)
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(os.path.join(out, "index.html")) as f:
            page = f.read()
        for stem in COMPILE_PLOTS:
            self.assertGreater(os.path.getsize(os.path.join(out, stem + ".png")), 10000, stem)
            self.assertIn(f'src="{stem}.png"', page)
        for section in ("gpus", "targets", "claims", "programs", "steps", "estimate", "plots"):
            self.assertIn(f'<h2 id="{section}">', page)
        # The page opens with the technique x GPU table, targets grouped by maker.
        self.assertLess(page.index('<h2 id="gpus">'), page.index('<h2 id="targets">'))
        for vendor in ("intel", "nvidia", "amd"):
            self.assertRegex(page, f'<th colspan="[0-9]+">{vendor}</th>')
        self.assertIn("A model, not a measurement", page)
        self.assertIn("not frame times", page)
        self.assertIn("10 iterations", page)
        with open(os.path.join(COMPILE_STEPS, "meta.json")) as f:
            for t in json.load(f)["targets"]:
                self.assertIn(f"<td>{t['pci_id']}</td>", page)
        # The claims are texbench's (texbench claims), one row per target and question: 28 targets.
        self.assertEqual(page.count("the compiler unrolls a const-bound loop"), 28)

    def test_compile_gate_page(self):
        current = os.path.join(self.tmp, "current")
        shutil.copytree(COMPILE_QUICK, current)
        path = os.path.join(current, "compile.csv")
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
        hit = next(r for r in rows if r["technique"] == "relief" and r["form"] == "uniform" and r["target"] == "tgl"
                   and r["stage"] == "fragment" and r["simd"] == "8")
        hit["cycles"] = str(int(hit["cycles"]) * 105 // 100)
        with open(path, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0].keys()), lineterminator="\n")
            w.writeheader()
            w.writerows(rows)
        out = os.path.join(self.tmp, "gate")
        r = plot(COMPILE_QUICK, current, "--out", out)
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(os.path.join(out, "index.html")) as f:
            page = f.read()
        self.assertIn("failed: 1 hurt", page)
        self.assertIn(f'<tr class="regressed"><td>hurt</td><td>{hit["name"]}</td><td>tgl</td>', page)
        self.assertIn("shader-db", page)

    def test_compile_and_timing_runs_are_not_mixed(self):
        self.assert_bad(plot(COMPILE_QUICK, FIXTURE), "two compile runs or two timing runs")

    def test_two_runs_mark_a_known_regression(self):
        base = self.copy_fixture("base")
        current = self.copy_fixture("current")
        # Make one config 30% slower in the current run, samples and summary alike.
        slow = "phong:mesh=torus:tess=32:view=45"
        for name, hit in run_edits.slow_config(current, slow, 1.3).items():
            self.assertGreater(hit, 0, f"{slow} is in the fixture's {name}")
        r = plot(base, current, "--out", os.path.join(self.tmp, "cmp"))
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(os.path.join(self.tmp, "cmp", "index.html")) as f:
            page = f.read()
        rows = re.findall(r'<tr id="cmp-[^"]*" class="([a-z-]+)"[^>]*><td class="name">([^<]*)</td><td>([a-z-]+)</td>',
                          page)
        self.assertIn(("regressed", slow, "regressed"), rows)
        self.assertEqual([r[1] for r in rows if r[0] == "regressed"], [slow], "only the slowed config")
        self.assertIn("The gate fails", page)
        self.assertLess(page.index("The gate fails"), page.index("<h2"), "the answer comes first")
        # No rule of its own: every config's class on the page is texbench compare's verdict.
        decided = json.loads(subprocess.run(
            [os.environ["TEXBENCH"], "compare", base, current, "--format", "json", "--allow-mismatch"],
            capture_output=True, text=True, timeout=300).stdout)
        self.assertIn("texbench compare: " + decided["summary"], page.replace("&#x27;", "'"))
        self.assertEqual([(r[1], r[0]) for r in rows], [(c["name"], c["verdict"]) for c in decided["configs"]],
                         "every config in compare's order (the chart's), with compare's verdict as its class")
        plain = page.replace("&quot;", '"').replace("&#x27;", "'")
        for c in decided["configs"]:
            if c.get("ratio") is not None:
                self.assertTrue(c["why"], c["name"])
                self.assertIn(c["why"], plain, "compare's own reason, on the page")
        self.assertGreater(os.path.getsize(os.path.join(self.tmp, "cmp", "compare.png")), 10000)

    def test_two_runs_colour_each_of_the_five_verdicts(self):
        base = self.copy_fixture("base")
        current = self.copy_fixture("current")
        # As tests/cli/test_compare.cpp's five cases: regressed, slower (3% where the frames are
        # tight), faster, improved, and the untouched configs unchanged or inconclusive.
        edits = {"phong:mesh=torus:tess=32:view=45": 1.3, "phong:mesh=plane:tess=8:view=45": 1.03,
                 "phong:mesh=torus:tess=8:view=45": 0.97, "texture:view=0": 0.8}
        for name, factor in edits.items():
            run_edits.slow_config(current, name, factor)
        out = os.path.join(self.tmp, "five")
        r = plot(base, current, "--out", out)
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(os.path.join(out, "index.html")) as f:
            page = f.read()
        rows = dict((name, cls) for cls, name, _ in re.findall(
            r'<tr id="cmp-[^"]*" class="([a-z-]+)"[^>]*><td class="name">([^<]*)</td><td>([a-z-]+)</td>', page))
        self.assertEqual(rows["phong:mesh=plane:tess=8:view=45"], "slower")
        self.assertEqual(rows["phong:mesh=torus:tess=8:view=45"], "faster")
        self.assertEqual({"regressed", "slower", "improved", "faster", "unchanged", "inconclusive"},
                         set(rows.values()) & {"regressed", "slower", "improved", "faster", "unchanged", "inconclusive"})
        # Each coloured (a badge and a row style of its own) and explained; the slowdown of
        # uncertain size listed on the first screen, apart from what fails the gate.
        for v in ("slower", "faster"):
            self.assertIn(f".verdict-{v} {{", page)
            self.assertIn(f"tr.{v} td {{", page)
            self.assertIn(f'<span class="verdict-{v}">{v} 1</span>', page)
        self.assertIn('<h2 id="worst">What fails the gate</h2>', page)
        self.assertIn('<h2 id="slower">Slower, by an amount', page)
        self.assertLess(page.index('id="slower"'), page.index('<h2 id="read"'), "on the first screen")
        self.assertIn("a real slowdown of uncertain size", page)

    @unittest.skipUnless(shutil.which("node"), "node is not installed")
    def test_table_sorting_compares_whole_numbers_only(self):
        # The page's own comparator, run by node: hashes that start with digits sort as text,
        # numbers as numbers, empty cells last.
        sys.path.insert(0, os.path.join(ROOT, "scripts"))
        from plotlib import page
        check = page.FUNCTIONS + """
const assert = require("assert");
assert(compareCells("1ad0ff", "1f85aa", false) < 0, "hashes as text");
assert(compareCells("1f85aa", "1ad0ff", false) > 0, "hashes as text");
assert(compareCells("10", "9", false) < 0, "a text column compares digits as text");
assert(compareCells("9", "10", true) < 0, "numbers as numbers");
assert(compareCells("2.5e-3", "0.01", true) < 0, "exponents are numbers");
assert(compareCells("-1", "0.5", true) < 0, "signs are numbers");
assert(compareCells("", "3", true) > 0 && compareCells("3", "", true) < 0, "empty last");
assert(!isNumber("1f85") && !isNumber("12 ms") && isNumber(" 42 ") && isNumber(".5"));
const row = {search: "pom:steps=8:form=const", technique: "pom", form: "const", chart: "steps ratios"};
assert(rowMatches(row, ["pom"]) && rowMatches(row, ["technique:pom", "form:const"]), "terms and keys");
assert(rowMatches(row, ["chart:ratios"]) && !rowMatches(row, ["chart:views"]), "lists match a member");
assert(!rowMatches(row, ["technique:po"]) && !rowMatches(row, ["relief"]), "keys match whole values");
assert(rowMatches(row, ["steps=8"]) && rowMatches(row, []), "text terms are substrings; no term keeps all");
"""
        r = subprocess.run(["node", "-e", check], capture_output=True, text=True, timeout=60)
        self.assertEqual(r.returncode, 0, r.stderr)

    def test_metadata_tables_are_not_sortable(self):
        run = self.copy_fixture("run")
        self.assertEqual(plot(run).returncode, 0)
        with open(os.path.join(run, "plots", "index.html")) as f:
            page = f.read()
        record = page[page.index("<details>"):]
        first_table = record[record.index("<table"):record.index(">", record.index("<table")) + 1]
        self.assertEqual(first_table, "<table>", "meta.json's record: no sorting")
        self.assertIn('<table class="sortable" id="results">', page, "the results table still sorts")

    def test_a_column_is_numeric_only_when_every_cell_is_a_number(self):
        sys.path.insert(0, os.path.join(ROOT, "scripts"))
        from plotlib import page
        self.assertTrue(page.numeric_column([1, 2.5, None, "3e-2"]))
        self.assertFalse(page.numeric_column(["1234567890123456", "1f85aa00bb11cc22"]), "hashes are text")
        self.assertFalse(page.numeric_column([None, ""]), "an empty column is not numeric")

    def test_flags_and_constant_columns(self):
        sys.path.insert(0, os.path.join(ROOT, "scripts"))
        from plotlib import run_page
        row = {"status": "ok", "frames": 12, "median_ms": 1.0, "ci_low_ms": 0.9, "ci_high_ms": 1.2, "ratio": None,
               "ratio_ci_low": None, "ratio_ci_high": None, "other_cpu": "0.9"}
        # Half-width (1.2 - 0.9) / 2 = 15% > 5%; 12 < 20 frames; 0.9 cores >= 0.25.
        self.assertEqual(run_page.flags(row), ["few-frames", "wide-interval", "busy"])
        quiet = dict(row, frames=500, ci_low_ms=0.99, ci_high_ms=1.01, other_cpu="0.02")
        self.assertEqual(run_page.flags(quiet), [])
        self.assertEqual(run_page.flags(dict(row, status="failed")), ["failed"])
        rows = [{"name": "a", "width": 64, "error": None, "view": 30}, {"name": "b", "width": 64, "error": "", "view": 45}]
        constant, empty = run_page.constant_columns(["name", "width", "error", "view"], rows)
        self.assertEqual(constant, {"width": "64"})
        self.assertEqual(empty, ["error"])

    def test_pareto_frontier(self):
        sys.path.insert(0, os.path.join(ROOT, "scripts"))
        from plotlib import charts
        points = [(1, 20, "a", ""), (2, 25, "b", ""), (3, 22, "c", ""), (4, 40, "d", ""), (0.5, 10, "e", "")]
        self.assertEqual([p[2] for p in charts.pareto(points)], ["e", "a", "b", "d"])

    def test_frontier_page(self):
        frontier = os.path.join(self.tmp, "frontier")
        shutil.copytree(FRONTIER_FIXTURE, frontier)
        r = plot(frontier)
        self.assertEqual(r.returncode, 0, r.stderr)
        out = os.path.join(frontier, "plots")
        with open(os.path.join(out, "index.html")) as f:
            page = f.read().replace("&quot;", '"').replace("&#x27;", "'")
        with open(os.path.join(frontier, "frontier.json")) as f:
            doc = json.load(f)
        scenes = list(dict.fromkeys(row["scene"] for row in doc["rows"]))
        for i in range(len(scenes)):
            png = os.path.join(out, f"frontier-{i}.png")
            self.assertGreater(os.path.getsize(png), 10000)
            self.assertIn(f'src="frontier-{i}.png"', page)
        for source in doc["sources"]:
            self.assertIn(source["source"], page)
        self.assertIn("The cheapest config for 30, 35, 40 dB", page)
        self.assertIn("Techniques on each source's frontier", page)
        # Every frontier row is on the page, named; no dominance judged here (texbench's marks).
        for row in doc["rows"]:
            if row["on_frontier"]:
                self.assertIn(row["name"], page)
        self.assertNotIn("http", page.replace("http-equiv", ""), "no network references")

    def test_a_run_page_links_its_frontier(self):
        run = self.copy_fixture("run")
        shutil.copytree(FRONTIER_FIXTURE, os.path.join(run, "frontier"))
        r = plot(run)
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(os.path.join(run, "plots", "index.html")) as f:
            page = f.read()
        self.assertIn('href="../frontier/plots/index.html"', page)
        self.assertTrue(os.path.isfile(os.path.join(run, "frontier", "plots", "index.html")))

    def test_a_damaged_frontier_is_refused(self):
        frontier = os.path.join(self.tmp, "frontier")
        shutil.copytree(FRONTIER_FIXTURE, frontier)
        with open(os.path.join(frontier, "frontier.json"), "w") as f:
            json.dump({"kind": "run"}, f)
        self.assert_bad(plot(frontier), "is not a frontier")
        shutil.copy(os.path.join(FRONTIER_FIXTURE, "frontier.json"), frontier)
        with open(os.path.join(frontier, "frontier.csv"), "w") as f:
            f.write("source,view\nx,1\n")
        self.assert_bad(plot(frontier), "has no 'name' column")
        self.assertFalse(os.path.exists(os.path.join(frontier, "plots")), "nothing half-written")

    def edited_copy(self, source, name, csv_name, csv_edit, json_name, json_edit):
        """A copy of `source` as `name`, its CSV's rows passed through `csv_edit` (which returns
        the rows, or None to keep them edited in place) and its JSON document through `json_edit`."""
        d = os.path.join(self.tmp, name)
        shutil.copytree(source, d)
        if csv_edit:
            path = os.path.join(d, csv_name)
            with open(path, newline="") as f:
                rows = list(csv.reader(f))
            rows = csv_edit(rows) or rows
            with open(path, "w", newline="") as f:
                csv.writer(f).writerows(rows)
        if json_edit:
            path = os.path.join(d, json_name)
            with open(path) as f:
                doc = json.load(f)
            json_edit(doc)
            with open(path, "w") as f:
                json.dump(doc, f)
        return d

    def assert_refused_as_claims_does(self, directory, needle):
        """scripts/plot refuses the directory with the one line `texbench claims` gives for it
        (issue 47: one reader per file kind, the page's and the C++ commands' alike)."""
        result = plot(directory)
        self.assert_bad(result, needle)
        claims = subprocess.run([os.environ.get("TEXBENCH", "texbench"), "claims", directory],
                                capture_output=True, text=True, timeout=300)
        self.assertEqual(claims.returncode, 2, claims.stderr)
        self.assertEqual(result.stderr.strip().removeprefix("plot: "),
                         claims.stderr.strip().removeprefix("texbench: "))
        self.assertFalse(os.path.exists(os.path.join(directory, "plots")), "nothing drawn")

    def test_a_frontier_dir_claims_refuses_is_refused_in_claims_words(self):
        # Issue 47, findings 7 and 10: each shape drew a page (or a traceback) that claims refused.
        def edited(name, json_edit=None, csv_edit=None):
            return self.edited_copy(FRONTIER_FIXTURE, name, "frontier.csv", csv_edit, "frontier.json", json_edit)

        def cell(column, value, row=1):
            def edit(rows):
                rows[row][rows[0].index(column)] = value
                return rows
            return edit

        cases = [
            ("sources-null", lambda d: d.update(sources=None), None, "sources is not a list"),
            ("cheapest-x", lambda d: d.update(cheapest="x"), None, "cheapest is not a list"),
            ("schema-99", lambda d: d.update(schema_version=99), None, "schema_version"),
            ("psnr-ninf", None, cell("psnr_db", "-inf"), "psnr_db"),
            ("psnr-neg", None, cell("psnr_db", "-5"), "not a PSNR"),
            ("psnr-huge", None, cell("psnr_db", "1e308"), "not a PSNR"),
            ("cost-huge", None, cell("cost", "1e308"), "not a cost"),
            ("on-frontier-2", None, cell("on_frontier", "2"), "not 0 or 1"),
            ("row-twice", None, lambda rows: rows + [rows[1]], "twice"),
            ("header-alone", lambda d: d.update(rows=[]), lambda rows: rows[:1], "holds no rows"),
            ("technique", None, cell("technique", "pom"), "not the technique config"),
            ("cheapest-cost-x", lambda d: next(c for c in d["cheapest"] if c["best"])["best"].update(cost="x"), None,
             "is not a config"),
            ("cheapest-lead-q", lambda d: next(c for c in d["cheapest"] if c["best"]).update(lead="q"), None,
             "is not a ratio of costs"),
        ]
        for name, json_edit, csv_edit, needle in cases:
            with self.subTest(name):
                self.assert_refused_as_claims_does(edited(name, json_edit, csv_edit), needle)
        # One of the pair missing: named as the frontier file it is, not as a run's meta.json.
        no_json = edited("no-json")
        os.remove(os.path.join(no_json, "frontier.json"))
        self.assert_bad(plot(no_json), "frontier.json")
        no_csv = edited("no-csv")
        os.remove(os.path.join(no_csv, "frontier.csv"))
        self.assert_bad(plot(no_csv), "frontier.csv")

    def test_a_compile_dir_claims_refuses_is_refused_in_claims_words(self):
        # Issue 47, findings 8 and 9: compile.csv's rules and compile.json's, the page's too.
        def edited(name, row_edit=None, json_edit=None):
            return self.edited_copy(COMPILE_QUICK, name, "compile.csv", row_edit, "compile.json", json_edit)

        def cell(column, value):
            def edit(rows):
                ok = next(i for i in range(1, len(rows)) if rows[i][rows[0].index("status")] == "ok")
                rows[ok][rows[0].index(column)] = value
            return edit

        def stats(value):
            def edit(doc):
                doc["rows"][0]["compiler_stats"] = value
            return edit

        cases = [
            ("vendor", cell("vendor", "zzz"), None, "vendor"),
            ("registers-neg", cell("instructions", "-5"), None, "instructions"),
            ("registers-frac", cell("registers", "2.5"), None, "registers"),
            ("simd", cell("simd", "7"), None, "simd"),
            ("stage", cell("stage", "zz"), None, "zz"),
            ("status", cell("status", "weird"), None, "weird"),
            ("no-column", lambda rows: [r[:-1] for r in rows], None, "column"),
            ("json-kind", None, lambda d: d.update(kind="run"), "kind 'run'"),
            ("json-schema", None, lambda d: d.update(schema_version=99), "schema 99"),
            ("json-rows", None, lambda d: d.update(rows=[]), "does not hold the rows"),
            ("json-stats-x", None, stats("x"), "compiler_stats is not an object"),
            ("json-stats-null", None, stats(None), "compiler_stats is not an object"),
            ("json-stats-neg", None, stats({"SGPRs": -1}), "not a figure"),
        ]
        for name, row_edit, json_edit, needle in cases:
            with self.subTest(name):
                self.assert_refused_as_claims_does(edited(name, row_edit, json_edit), needle)
        empty = edited("empty-json")
        with open(os.path.join(empty, "compile.json"), "w"):
            pass
        self.assert_refused_as_claims_does(empty, "compile.json")
        gone = edited("no-json")
        os.remove(os.path.join(gone, "compile.json"))
        self.assert_refused_as_claims_does(gone, "no compile.json")

    def test_fits_are_read_and_labelled_on_the_steps_chart(self):
        # The fixture predates fits.csv (a run without one still draws); add one as texbench
        # writes it, with one fitted series and one listed with a note.
        sys.path.insert(0, os.path.join(ROOT, "scripts"))
        from plotlib import charts, run_data
        run = self.copy_fixture("run")
        names = "pom:steps=8:form=unrolled:view=45;pom:steps=16:form=unrolled:view=45"
        with open(os.path.join(run, "fits.csv"), "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["series", "technique", "form", "variable", "points", "x", "median_ms", "fixed_ms",
                        "fixed_ci_low", "fixed_ci_high", "slope_ms", "slope_ci_low", "slope_ci_high", "r2",
                        "configs", "note"])
            w.writerow(["pom:form=unrolled:view=45", "pom", "unrolled", "steps", 2, "8;16", "1;2", 0.1, 0.05,
                        0.15, 0.125, 0.12, 0.13, 1, names, ""])
            w.writerow(["pom:form=uniform:view=45", "pom", "uniform", "steps", 2, "8;16", "1;2", "", "", "", "",
                        "", "", "", "pom:steps=8:form=uniform:view=45;pom:steps=16:form=uniform:view=45",
                        "fewer than three distinct steps values (2): no fit"])
        loaded = run_data.Run(run)
        self.assertEqual(len(loaded.fits), 1, "the unfitted series is listed, not drawn")
        fit = loaded.fit_for(names.split(";"), "steps")
        self.assertAlmostEqual(fit["slope_ms"], 0.125)
        self.assertIsNone(loaded.fit_for(names.split(";"), "triangles"))
        fig, names = charts.steps(loaded)
        self.assertIn("pom:steps=8:form=unrolled:view=45", names, "the chart names the configs it drew")
        labels = [t.get_text() for ax in fig.axes if ax.get_legend() for t in ax.get_legend().get_texts()]
        self.assertTrue(any("0.125 ms/step [0.12, 0.13]" in l for l in labels), labels)

    def test_bad_inputs(self):
        self.assert_bad(plot(os.path.join(self.tmp, "nowhere")), "no run directory")
        empty = os.path.join(self.tmp, "empty")
        os.makedirs(empty)
        self.assert_bad(plot(empty), "is empty")
        run = self.copy_fixture("cols")
        with open(os.path.join(run, "results.csv"), "w") as f:
            f.write("name,technique\nphong,phong\n")
        self.assert_bad(plot(run), "has no 'form' column")
        self.assertFalse(os.path.exists(os.path.join(run, "plots")), "nothing half-written")
        none_ok = self.copy_fixture("failed")
        path = os.path.join(none_ok, "results.csv")
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
            fields = list(rows[0].keys())
        for row in rows:
            row["status"] = "failed"
        with open(path, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=fields)
            w.writeheader()
            w.writerows(rows)
        self.assert_bad(plot(none_ok), "no successful config")
        self.assert_bad(plot(FIXTURE, "--format", "gif"), "--format")
        self.assert_bad(plot(FIXTURE, FIXTURE, FIXTURE), "one run directory, or two")
        garbage = self.copy_fixture("garbage")
        with open(os.path.join(garbage, "meta.json"), "w") as f:
            f.write("{nope")
        self.assert_bad(plot(garbage), "not valid JSON")


if __name__ == "__main__":
    unittest.main()
