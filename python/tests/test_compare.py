"""m.compare (the compare op from Python): rbhd's own execution, handed back as a candidate, agrees;
a candidate that carries its input u(t) (u_ columns) is compared under that input; a candidate of the
wrong width is a coded error."""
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


def test_the_candidates_own_input_drives_the_reference():
    """The chapter's point from rest under u(t) = (1, 2t) (no wall within t ≤ 0.5): x = t²/2, y = t³/3."""
    m = rbhd.Model(str(MODELS / "chapter.json"))
    rows = [[t, t * t / 2, t ** 3 / 3, t, t * t, 1.0, 2 * t] for t in (k * 0.01 for k in range(51))]
    columns = ["t", "q_x", "q_y", "qd_x", "qd_y", "u_ux", "u_uy"]
    a = m.compare(rows, columns=columns)
    assert a["verdict"] == "agrees", a["differences"]
    assert a["reference"]["input"] == "candidate"
    assert a["max_state_error"]["total"]["relative"] < 1e-12
    rows[3][6] = float("nan")
    with pytest.raises(rbhd.Error) as e:
        m.compare(rows, columns=columns)
    assert e.value.code == "not_a_number" and "rows[3][6]" in str(e.value)  # the module reads the numbers: row 3, column 6
