"""How a claim's number is printed: its unit, scale and digits. A claim spec
names one of these; the readers and rules print every number through it, so
that the number, its error, its interval and the range read alike."""
import math


class Unit:
    def __init__(self, suffix="", scale=1.0, digits="%.3g", signed=False):
        self.suffix, self.scale, self.digits, self.signed = suffix, scale, digits, signed

    def __call__(self, v, signed=None):
        """A value, e.g. "+55.5 %"; signed=False for an error or a distance."""
        if v is None or not math.isfinite(v):
            return "n/a" if v is None or math.isnan(v) else ("∞" if v > 0 else "−∞")
        signed = self.signed if signed is None else signed
        text = self.digits % (v * self.scale)
        if signed and v * self.scale > 0 and not text.startswith("+"):
            text = "+" + text
        return text + self.suffix

    def size(self, v):
        """An error, half-width or distance (never signed)."""
        return self(abs(v), signed=False) if v is not None and math.isfinite(v) else "n/a"

    def range(self, lo, hi):
        """The range of a claim: "[35, 65] %", "< 5 %", "> 0"."""
        def bare(x):
            return "%g" % (x * self.scale)
        if lo is None and hi is None:
            return "any"
        if lo is None:
            return "< %s%s" % (bare(hi), self.suffix)
        if hi is None:
            return "> %s%s" % (bare(lo), self.suffix)
        return "[%s, %s]%s" % (bare(lo), bare(hi), self.suffix)


PERCENT = Unit(" %", 100.0, "%.1f", signed=True)
FRACTION = Unit("", 1.0, "%.3g")
EXPONENT = Unit("", 1.0, "%.2f")
COUNT = Unit("", 1.0, "%.0f")
RATIO = Unit("", 1.0, "%.2f")
