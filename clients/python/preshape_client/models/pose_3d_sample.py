from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

T = TypeVar("T", bound="Pose3DSample")


@_attrs_define
class Pose3DSample:
    """A free object's pose at one instant: its centre and its turn since the start.

    Attributes:
        center (list[float]): The centre of gravity (m).
        rotation_vector_deg (list[float]): The rotation from the starting orientation, in the tank's frame: its axis
            (right-handed) times its angle (degrees).
        time_s (float):
    """

    center: list[float]
    rotation_vector_deg: list[float]
    time_s: float
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        center = self.center

        rotation_vector_deg = self.rotation_vector_deg

        time_s = self.time_s

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "center": center,
                "rotation_vector_deg": rotation_vector_deg,
                "time_s": time_s,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        center = cast(list[float], d.pop("center"))

        rotation_vector_deg = cast(list[float], d.pop("rotation_vector_deg"))

        time_s = d.pop("time_s")

        pose_3d_sample = cls(
            center=center,
            rotation_vector_deg=rotation_vector_deg,
            time_s=time_s,
        )

        pose_3d_sample.additional_properties = d
        return pose_3d_sample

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
