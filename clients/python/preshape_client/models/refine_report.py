from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

T = TypeVar("T", bound="RefineReport")


@_attrs_define
class RefineReport:
    """What the refinement did, for the answer's report.

    Attributes:
        line (str): Which lines were searched, in order.
        simulations (int):
        stop_reason (str):
        wall_time_s (float):
        rounds (int | Unset): Rounds of simulation, one after another: a round is one point, or two side by side (a
            point and its companion). The answer's latency is that of its rounds. Default: 0.
    """

    line: str
    simulations: int
    stop_reason: str
    wall_time_s: float
    rounds: int | Unset = 0
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        line = self.line

        simulations = self.simulations

        stop_reason = self.stop_reason

        wall_time_s = self.wall_time_s

        rounds = self.rounds

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "line": line,
                "simulations": simulations,
                "stop_reason": stop_reason,
                "wall_time_s": wall_time_s,
            }
        )
        if rounds is not UNSET:
            field_dict["rounds"] = rounds

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        line = d.pop("line")

        simulations = d.pop("simulations")

        stop_reason = d.pop("stop_reason")

        wall_time_s = d.pop("wall_time_s")

        rounds = d.pop("rounds", UNSET)

        refine_report = cls(
            line=line,
            simulations=simulations,
            stop_reason=stop_reason,
            wall_time_s=wall_time_s,
            rounds=rounds,
        )

        refine_report.additional_properties = d
        return refine_report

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
