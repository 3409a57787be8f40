#!/usr/bin/env python3
"""The README's paper-versus-ours table, written from a published report.json
(tools/publish_results.py), so that the README quotes the study and nothing else.

  readme_study_table.py docs/results/paper/report.json        print the table
  readme_study_table.py docs/results/paper/report.json --check README.md
      exit 1 unless README.md holds exactly that table between the lines
      <!-- study-table:begin --> and <!-- study-table:end -->

One row per claim of the report (tools/report/arches_report/claims.py): the
paper's statement, this study's number (shortened: the report has the full text
with its between-replica sd and its reason), the verdict, and for a claim held
back only by a non-steady point the rule's provisional reading of the number
alone. A report of two sizes gives a number and a verdict per size in one row
(the provisional reading in parentheses after "not resolved")."""
import json
import re
import sys

BEGIN, END = "<!-- study-table:begin -->", "<!-- study-table:end -->"


def short(number):
    """The report's number without its bookkeeping: the between-replica sd, the
    tail fit's model choice and sample size, and second clauses after ';'."""
    s = re.sub(r" \(between-replica s[de]m? [^)]*\)", "", number)
    s = s.split(", best by AIC")[0].split("; ")[0]
    s += ")" * (s.count("(") - s.count(")"))    # a clause cut inside parentheses
    return s.replace("|", "\\|")


def _bold(c):
    """The verdict, bold when decided."""
    return "**%s**" % c["verdict"] if c["verdict"] != "not resolved" else "not resolved"


def _verdict(c):
    """The verdict cell of a size's column: a held-back claim's provisional reading after it."""
    alone = c.get("on_number_alone") if c["verdict"] == "not resolved" else ""
    return _bold(c) + (" (alone: %s)" % alone if alone else "")


def table(report):
    """One row per claim. With one size: its number, its verdict and the provisional
    reading; with several: a number and a verdict per size (a claim a size lacks is
    left blank there), the claims in the order of the first size that has them."""
    claims = report["claims"]
    sizes = sorted({c["grains"] for c in claims})
    if len(sizes) == 1:
        rows = ["| | the paper | this study, N = %d | verdict | on the number alone (provisional) |" % sizes[0],
                "|---|---|---|---|---|"]
        for c in claims:
            rows.append("| %s | %s | %s | %s | %s |" % (c["figure"], c["statement"].replace("|", "\\|"),
                                                        short(c["number"]), _bold(c), c["on_number_alone"] or ""))
        return "\n".join(rows) + "\n"
    order, by = [], {}
    for c in claims:
        k = c.get("key") or (c["figure"], c["statement"])
        if k not in by:
            order.append(k)
            by[k] = {}
        by[k][c["grains"]] = c
    head = "| | the paper | " + " | ".join("N = %d | verdict" % n for n in sizes) + " |"
    rows = [head, "|---|---|" + "---|---|" * len(sizes)]
    for k in order:
        first = next(iter(by[k].values()))
        cells = []
        for n in sizes:
            c = by[k].get(n)
            cells += [short(c["number"]), _verdict(c)] if c else ["", ""]
        rows.append("| %s | %s | %s |" % (first["figure"], first["statement"].replace("|", "\\|"), " | ".join(cells)))
    return "\n".join(rows) + "\n"


def main(argv):
    if len(argv) not in (2, 4) or (len(argv) == 4 and argv[2] != "--check"):
        sys.exit(__doc__)
    text = table(json.load(open(argv[1], encoding="utf-8")))
    if len(argv) == 2:
        sys.stdout.write(text)
        return 0
    readme = open(argv[3], encoding="utf-8").read()
    if BEGIN not in readme or END not in readme:
        print("readme_study_table: %s: no %s ... %s block" % (argv[3], BEGIN, END), file=sys.stderr)
        return 1
    held = readme.split(BEGIN, 1)[1].split(END, 1)[0].strip("\n") + "\n"
    if held != text:
        print("readme_study_table: %s: the study table differs from the one %s gives; paste the output of "
              "`tools/readme_study_table.py %s`" % (argv[3], argv[1], argv[1]), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
