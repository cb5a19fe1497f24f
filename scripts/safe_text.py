"""Text from a submission, made safe where the scripts print it or write it to a CSV.

A student's id, file names, a grader's message can hold control characters: ESC [ ... and a
carriage return rewrite what a terminal shows (a failing row made to read "passed"). And a CSV
cell that starts with = + - @ runs as a formula in a spreadsheet (OWASP's CSV injection).
    terminal_text(s): every control character but newline and tab (C0, DEL, C1 among them
                      U+009B, a one-character CSI) becomes U+FFFD, as the grader's table does
                      (tests/grading/report_text.h, terminalText)
    csv_cell(v):      terminal_text, then a leading = + - @ (or tab, CR) made text with a '
Debian's python3 only.
"""
import re

REPLACEMENT = "\ufffd"
CONTROL = re.compile("[\x00-\x08\x0b-\x1f\x7f-\x9f\ufffe\uffff]")
FORMULA_STARTS = ("=", "+", "-", "@", "\t", "\r")


def terminal_text(value):
    return CONTROL.sub(REPLACEMENT, str(value))


def csv_cell(value):
    """A cell a spreadsheet shows as the text it is; numbers are left numbers."""
    if not isinstance(value, str):
        return value
    return ("'" if value[:1] in FORMULA_STARTS else "") + terminal_text(value)
