from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="InstabilityReport")


@_attrs_define
class InstabilityReport:
    """Where and when a run's numbers stopped being physical (`end_reason: "unstable"`).

    Attributes:
        position (list[float]): Where the worst particle or cell was (m).
        step (int): The step that failed (the result holds the steps before it).
        time_s (float): Simulated time of that step (s).
        what (str): What went wrong, and what to change.
    """

    position: list[float]
    step: int
    time_s: float
    what: str
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        position = self.position

        step = self.step

        time_s = self.time_s

        what = self.what

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "position": position,
                "step": step,
                "time_s": time_s,
                "what": what,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        position = cast(list[float], d.pop("position"))

        step = d.pop("step")

        time_s = d.pop("time_s")

        what = d.pop("what")

        instability_report = cls(
            position=position,
            step=step,
            time_s=time_s,
            what=what,
        )

        instability_report.additional_properties = d
        return instability_report

    @property
    def additional_keys(self) -> list[str]:
        return list(self.additional_properties.keys())

    def __getitem__(self, key: str) -> Any:
        return self.additional_properties[key]

    def __setitem__(self, key: str, value: Any) -> None:
        self.additional_properties[key] = value

    def __delitem__(self, key: str) -> None:
        del self.additional_properties[key]

    def __contains__(self, key: str) -> bool:
        return key in self.additional_properties
