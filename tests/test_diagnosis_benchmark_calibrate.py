"""The calibration's thresholds file: recalibrating one landing keeps the other's section."""
from __future__ import annotations

from benchmarks.diagnosis.calibrate import merged


def test_recalibrating_heel_first_keeps_the_forefoot_section_and_the_reverse():
    document = {"reduction_threshold": 0.5, "structure_threshold_percent": 1.5,
                "landings": {"forefoot": {"reduction_threshold": 0.9, "structure_threshold_percent": 2.9}}}
    heel = merged(document, {"reduction_threshold": 0.6, "structure_threshold_percent": 1.4}, landing="heel")
    assert heel == {"reduction_threshold": 0.6, "structure_threshold_percent": 1.4,
                    "landings": document["landings"]}
    forefoot = merged(heel, {"reduction_threshold": 0.8}, landing="forefoot")
    assert forefoot["reduction_threshold"] == 0.6 and forefoot["landings"] == {"forefoot": {"reduction_threshold": 0.8}}
    assert merged({}, {"reduction_threshold": 0.6}, landing="heel") == {"reduction_threshold": 0.6}
