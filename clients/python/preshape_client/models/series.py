from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

T = TypeVar("T", bound="Series")


@_attrs_define
class Series:
    """Time series, one entry per step (thinned evenly to at most 4000 points on long runs).

    Attributes:
        force_x (list[float]):
        force_y (list[float]):
        moment_z (list[float]):
        t (list[float]):
        angle_deg (list[float] | Unset):
        center_x (list[float] | Unset):
        center_y (list[float] | Unset):
        pose_t (list[float] | Unset): A free object's pose over time: its own times (one per step, thinned the same
            way), the object frame's origin (the scene's `center`, m) and angle (deg). Empty otherwise.
    """

    force_x: list[float]
    force_y: list[float]
    moment_z: list[float]
    t: list[float]
    angle_deg: list[float] | Unset = UNSET
    center_x: list[float] | Unset = UNSET
    center_y: list[float] | Unset = UNSET
    pose_t: list[float] | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        force_x = self.force_x

        force_y = self.force_y

        moment_z = self.moment_z

        t = self.t

        angle_deg: list[float] | Unset = UNSET
        if not isinstance(self.angle_deg, Unset):
            angle_deg = self.angle_deg

        center_x: list[float] | Unset = UNSET
        if not isinstance(self.center_x, Unset):
            center_x = self.center_x

        center_y: list[float] | Unset = UNSET
        if not isinstance(self.center_y, Unset):
            center_y = self.center_y

        pose_t: list[float] | Unset = UNSET
        if not isinstance(self.pose_t, Unset):
            pose_t = self.pose_t

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "force_x": force_x,
                "force_y": force_y,
                "moment_z": moment_z,
                "t": t,
            }
        )
        if angle_deg is not UNSET:
            field_dict["angle_deg"] = angle_deg
        if center_x is not UNSET:
            field_dict["center_x"] = center_x
        if center_y is not UNSET:
            field_dict["center_y"] = center_y
        if pose_t is not UNSET:
            field_dict["pose_t"] = pose_t

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        force_x = cast(list[float], d.pop("force_x"))

        force_y = cast(list[float], d.pop("force_y"))

        moment_z = cast(list[float], d.pop("moment_z"))

        t = cast(list[float], d.pop("t"))

        angle_deg = cast(list[float], d.pop("angle_deg", UNSET))

        center_x = cast(list[float], d.pop("center_x", UNSET))

        center_y = cast(list[float], d.pop("center_y", UNSET))

        pose_t = cast(list[float], d.pop("pose_t", UNSET))

        series = cls(
            force_x=force_x,
            force_y=force_y,
            moment_z=moment_z,
            t=t,
            angle_deg=angle_deg,
            center_x=center_x,
            center_y=center_y,
            pose_t=pose_t,
        )

        series.additional_properties = d
        return series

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
