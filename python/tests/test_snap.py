"""snap=True (docs/protocol.md §4.13, docs/python.md §2): a touching state typed in double, asked in
mp50, is moved onto its manifold and answered as double answers it; without it, state_not_in_domain."""
import pytest

import rbhd
from conftest import MODELS

STATE = (["L", "Lt"], [0, 1.0449208736014398, 0.1], [0, 0, 0])  # the rocking block at rest on its left corner


@pytest.fixture(scope="module")
def block():
    return rbhd.Model(str(MODELS / "rocking_block.json"))


def test_without_snap_the_double_state_is_outside_the_domain_in_mp50(block):
    with pytest.raises(rbhd.Error) as e:
        block.flow(*STATE, scalar="mp50")
    assert e.value.code == "state_not_in_domain" and "a_L = -" in e.value.message


def test_with_snap_mp50_answers_as_double(block):
    a = block.flow(*STATE, scalar="mp50", snap=True)
    d = block.flow(*STATE, scalar="double")
    assert "snapped" not in d
    s = a["snapped"]
    assert 0 < float(s["distance"]) <= 8 * 2.0**-52
    assert len(s["q"]) == 3 and len(s["qd"]) == 3
    assert all(abs(float(x) - y) <= 1e-13 for x, y in zip(a["qdd"], d["qdd"]))
    assert abs(float(a["lambda"]["L"]) - d["lambda"]["L"]) <= 1e-13


def test_a_state_farther_than_the_distance_stays_an_error(block):
    mode, q, qd = STATE
    with pytest.raises(rbhd.Error) as e:
        block.flow(mode, [0, q[1] - 1e-3, q[2]], qd, scalar="mp50", snap=True)
    assert e.value.code == "state_not_in_domain"
    assert block.flow(mode, [0, q[1] - 1e-3, q[2]], qd, scalar="mp50", snap=True, snap_distance="1e-2")["snapped"]


def test_snap_distance_without_snap_is_a_usage_error(block):
    with pytest.raises(rbhd.Error) as e:
        block.domain(*STATE, scalar="mp50", snap_distance="1e-12")
    assert e.value.code == "usage"
