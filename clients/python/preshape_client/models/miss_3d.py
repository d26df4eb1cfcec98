from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="Miss3D")


@_attrs_define
class Miss3D:
    """How far a moment vector lies from the desired one.

    Attributes:
        angle_deg (float): The angle between them (degrees).
        relative_norm (float): `|achieved - desired| / |desired|`.
    """

    angle_deg: float
    relative_norm: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        angle_deg = self.angle_deg

        relative_norm = self.relative_norm

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "angle_deg": angle_deg,
                "relative_norm": relative_norm,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        angle_deg = d.pop("angle_deg")

        relative_norm = d.pop("relative_norm")

        miss_3d = cls(
            angle_deg=angle_deg,
            relative_norm=relative_norm,
        )

        miss_3d.additional_properties = d
        return miss_3d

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
