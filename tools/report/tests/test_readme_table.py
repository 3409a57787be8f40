"""The README's paper-versus-ours table is the one the published study's
report.json gives (tools/readme_study_table.py), so the README cannot quote a
number the study does not hold."""
import os
import subprocess
import sys

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "tools"))

import readme_study_table as rst  # noqa: E402


def test_the_readme_holds_the_published_study_table():
    r = subprocess.run([sys.executable, os.path.join(ROOT, "tools", "readme_study_table.py"),
                        os.path.join(ROOT, "docs", "results", "paper", "report.json"), "--check",
                        os.path.join(ROOT, "README.md")], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    assert r.returncode == 0, r.stdout


def test_a_changed_number_is_caught(tmp_path):
    report = {"claims": [{"grains": 512, "figure": "Fig. 4a", "statement": "MSC mean F_n ≈ 50 % larger",
                          "number": "+61.9 % ± 12.4 % (between-replica sd 30.4 %, M = 6) at Γ = 4.93",
                          "verdict": "not resolved", "on_number_alone": "not resolved"}]}
    text = rst.table(report)
    assert "| +61.9 % ± 12.4 % at Γ = 4.93 | not resolved | not resolved |" in text
    readme = tmp_path / "README.md"
    readme.write_text("x\n%s\n%s%s\n" % (rst.BEGIN, text.replace("61.9", "60.0"), rst.END), encoding="utf-8")
    (tmp_path / "report.json").write_text(__import__("json").dumps(report), encoding="utf-8")
    assert rst.main(["x", str(tmp_path / "report.json"), "--check", str(readme)]) == 1
    readme.write_text("x\n%s\n%s%s\n" % (rst.BEGIN, text, rst.END), encoding="utf-8")
    assert rst.main(["x", str(tmp_path / "report.json"), "--check", str(readme)]) == 0


def test_short_numbers_drop_the_bookkeeping_and_close_their_parentheses():
    assert rst.short("α = 1.62 [1.27, 2.21], best by AIC: stretched_exponential, 3202 tail forces") == \
        "α = 1.62 [1.27, 2.21]"
    assert rst.short("largest |value| of 600 packings: 36.7 % (Γ = 8.50; mean there +17.2 %)") == \
        "largest \\|value\\| of 600 packings: 36.7 % (Γ = 8.50)"


def test_two_sizes_share_a_row_per_claim():
    def c(n, number, verdict, alone=""):
        return {"grains": n, "key": "largest_arch", "figure": "Fig. 2c", "statement": "no arch of more than 10 grains",
                "number": number, "verdict": verdict, "on_number_alone": alone}
    text = rst.table({"claims": [c(512, "largest arch: 9 grains", "reproduced"),
                                 c(2048, "largest arch: 12 grains", "not resolved", "not reproduced")]})
    lines = text.splitlines()
    assert lines[0] == "| | the paper | N = 512 | verdict | N = 2048 | verdict |"
    assert len(lines) == 3   # the header, the rule and one row for the claim of both sizes
    assert lines[2] == ("| Fig. 2c | no arch of more than 10 grains | largest arch: 9 grains | **reproduced** | "
                        "largest arch: 12 grains | not resolved (alone: not reproduced) |")
