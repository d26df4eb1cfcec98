from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="FingerAnswer")


@_attrs_define
class FingerAnswer:
    """One finger of the answer.

    Attributes:
        joints_deg (list[float]): `[proximal, distal]` (degrees), as a 3D scene's finger's `joints_deg`.
        name (str):
    """

    joints_deg: list[float]
    name: str
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        joints_deg = self.joints_deg

        name = self.name

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "joints_deg": joints_deg,
                "name": name,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        joints_deg = cast(list[float], d.pop("joints_deg"))

        name = d.pop("name")

        finger_answer = cls(
            joints_deg=joints_deg,
            name=name,
        )

        finger_answer.additional_properties = d
        return finger_answer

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
