from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="BodyVelocity")


@_attrs_define
class BodyVelocity:
    """A free object's velocities at the end of the run.

    Attributes:
        angular_rad_s (float): Counter-clockwise (rad/s).
        linear (list[float]): Velocity of the centre of gravity (m/s).
    """

    angular_rad_s: float
    linear: list[float]
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        angular_rad_s = self.angular_rad_s

        linear = self.linear

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "angular_rad_s": angular_rad_s,
                "linear": linear,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        angular_rad_s = d.pop("angular_rad_s")

        linear = cast(list[float], d.pop("linear"))

        body_velocity = cls(
            angular_rad_s=angular_rad_s,
            linear=linear,
        )

        body_velocity.additional_properties = d
        return body_velocity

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
