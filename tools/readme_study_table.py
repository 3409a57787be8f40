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
back only by a non-steady point the rule's provisional reading of the number alone."""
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


def table(report):
    claims = report["claims"]
    sizes = sorted({c["grains"] for c in claims})
    many = len(sizes) > 1
    head = "| | the paper | %s | verdict | on the number alone (provisional) |" % (
        "this study" if many else "this study, N = %d" % sizes[0])
    rows = [head, "|---|---|---|---|---|"]
    for c in claims:
        where = (" (N = %d)" % c["grains"]) if many else ""
        verdict = "**%s**" % c["verdict"] if c["verdict"] != "not resolved" else "not resolved"
        rows.append("| %s%s | %s | %s | %s | %s |" % (c["figure"], where, c["statement"].replace("|", "\\|"),
                                                    short(c["number"]), verdict, c["on_number_alone"] or ""))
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
