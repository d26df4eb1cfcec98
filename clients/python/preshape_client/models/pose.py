from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="Pose")


@_attrs_define
class Pose:
    """A free object's pose at the end of the run.

    Attributes:
        angle_deg (float): As the scene's `object.angle_deg`, counter-clockwise.
        center (list[float]): The object frame's origin, as the scene's `object.center` (m).
        center_of_gravity (list[float]): The area centroid (m).
    """

    angle_deg: float
    center: list[float]
    center_of_gravity: list[float]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        angle_deg = self.angle_deg

        center = self.center

        center_of_gravity = self.center_of_gravity

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "angle_deg": angle_deg,
                "center": center,
                "center_of_gravity": center_of_gravity,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        angle_deg = d.pop("angle_deg")

        center = cast(list[float], d.pop("center"))

        center_of_gravity = cast(list[float], d.pop("center_of_gravity"))

        pose = cls(
            angle_deg=angle_deg,
            center=center,
            center_of_gravity=center_of_gravity,
        )

        pose.additional_properties = d
        return pose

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
