from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="HandSummary")


@_attrs_define
class HandSummary:
    """The hand at the start and the end of the run.

    Attributes:
        aperture_end (float):
        aperture_start (float):
        force (list[float]): Window-averaged force the fluid exerts on the hand (N/m): what the actuators push against.
        joints_end_deg (list[float]):
    """

    aperture_end: float
    aperture_start: float
    force: list[float]
    joints_end_deg: list[float]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        aperture_end = self.aperture_end

        aperture_start = self.aperture_start

        force = self.force

        joints_end_deg = self.joints_end_deg

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "aperture_end": aperture_end,
                "aperture_start": aperture_start,
                "force": force,
                "joints_end_deg": joints_end_deg,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        aperture_end = d.pop("aperture_end")

        aperture_start = d.pop("aperture_start")

        force = cast(list[float], d.pop("force"))

        joints_end_deg = cast(list[float], d.pop("joints_end_deg"))

        hand_summary = cls(
            aperture_end=aperture_end,
            aperture_start=aperture_start,
            force=force,
            joints_end_deg=joints_end_deg,
        )

        hand_summary.additional_properties = d
        return hand_summary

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
