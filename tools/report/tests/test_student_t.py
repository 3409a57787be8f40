"""Student-t quantiles against the tabulated two-sided 95 % values."""
import math

import pytest

from arches_report.student_t import normal_quantile, two_sided


@pytest.mark.parametrize("dof, table", [(1, 12.706), (2, 4.303), (3, 3.182), (4, 2.776), (10, 2.228),
                                        (30, 2.042)])
def test_two_sided_95(dof, table):
    assert two_sided(0.95, dof) == pytest.approx(table, abs=5e-4)


def test_normal_limit():
    assert two_sided(0.95, math.inf) == pytest.approx(1.95996, abs=1e-4)
    assert normal_quantile(0.975) == pytest.approx(1.95996, abs=1e-4)
