from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="Palm3DSpec")


@_attrs_define
class Palm3DSpec:
    """The palm: a box from the wrist point along the approach direction, and its pose.

    Attributes:
        orientation_deg (list[float] | Unset): `[roll, pitch, yaw]` (degrees) of the palm's frame: its x axis is the
            approach direction, its y axis runs across the palm from the thumb's side to the fingers', its z axis along the
            row of fingers. Default [0, 0, -90]: approaching downwards (-y in the tank), as the 2D hand's default.
        position (list[float] | Unset): Wrist point (m), default [0.3, 0.55, 0.3], above the default object.
        size (list[float] | Unset): The palm's extent (m) across (its y) and along the row of fingers (its z), default
            [0.06, 0.1]; the finger bases lie on its far face.
        speed (float | Unset): Palm speed along the approach direction (m/s), default 0. Default: 0.0.
    """

    orientation_deg: list[float] | Unset = UNSET
    position: list[float] | Unset = UNSET
    size: list[float] | Unset = UNSET
    speed: float | Unset = 0.0

    def to_dict(self) -> dict[str, Any]:
        orientation_deg: list[float] | Unset = UNSET
        if not isinstance(self.orientation_deg, Unset):
            orientation_deg = self.orientation_deg

        position: list[float] | Unset = UNSET
        if not isinstance(self.position, Unset):
            position = self.position

        size: list[float] | Unset = UNSET
        if not isinstance(self.size, Unset):
            size = self.size

        speed = self.speed

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if orientation_deg is not UNSET:
            field_dict["orientation_deg"] = orientation_deg
        if position is not UNSET:
            field_dict["position"] = position
        if size is not UNSET:
            field_dict["size"] = size
        if speed is not UNSET:
            field_dict["speed"] = speed

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        orientation_deg = cast(list[float], d.pop("orientation_deg", UNSET))

        position = cast(list[float], d.pop("position", UNSET))

        size = cast(list[float], d.pop("size", UNSET))

        speed = d.pop("speed", UNSET)

        palm_3d_spec = cls(
            orientation_deg=orientation_deg,
            position=position,
            size=size,
            speed=speed,
        )

        return palm_3d_spec
