"""m.compare (the compare op from Python): rbhd's own execution, handed back as a candidate, agrees;
a candidate of the wrong width is a coded error."""
import pytest

import rbhd
from conftest import MODELS


def ball_rows(model):
    """The ball dropped from y = 1 (impact at t = √(2/g)), sampled every 0.01 s, as rows [t, x, y, ẋ, ẏ]."""
    run = model.simulate([], [0, 1], [0, 0], until=1, output_step=0.01, trajectory=True)
    tr = run["trajectory"]
    rows = []
    for t, q, qd in zip(tr["t"], tr["q"], tr["qd"]):
        if rows and float(t) == rows[-1][0]:
            rows[-1] = [float(t), *map(float, q), *map(float, qd)]  # the state after an event at the same t
        else:
            rows.append([float(t), *map(float, q), *map(float, qd)])
    return rows


def test_own_execution_agrees():
    m = rbhd.Model(str(MODELS / "ball.json"))
    a = m.compare(ball_rows(m))
    assert a["verdict"] == "agrees", a
    assert len(a["events"]) == 1 and not a["extra_events"]


def test_a_row_of_the_wrong_width_is_a_coded_error():
    m = rbhd.Model(str(MODELS / "ball.json"))
    with pytest.raises(rbhd.Error) as e:
        m.compare([[0, 0, 1, 0]])
    assert e.value.code in ("dimension_mismatch", "parse_error")
