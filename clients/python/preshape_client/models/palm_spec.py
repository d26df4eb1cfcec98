from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="PalmSpec")


@_attrs_define
class PalmSpec:
    """The palm: its wrist point, where it points and how fast it moves that way.

    Attributes:
        approach_deg (float | Unset): Direction the hand points and moves in (degrees from +x), default -90 (down).
            Default: -90.0.
        position (list[float] | Unset): Wrist point (m), default (0.5, 0.7).
        speed (float | Unset): Palm speed along the approach direction (m/s), default 0. Default: 0.0.
        width (float | Unset): Distance between the two finger bases (m), default 0.04. Default: 0.04.
    """

    approach_deg: float | Unset = -90.0
    position: list[float] | Unset = UNSET
    speed: float | Unset = 0.0
    width: float | Unset = 0.04

    def to_dict(self) -> dict[str, Any]:
        approach_deg = self.approach_deg

        position: list[float] | Unset = UNSET
        if not isinstance(self.position, Unset):
            position = self.position

        speed = self.speed

        width = self.width

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if approach_deg is not UNSET:
            field_dict["approach_deg"] = approach_deg
        if position is not UNSET:
            field_dict["position"] = position
        if speed is not UNSET:
            field_dict["speed"] = speed
        if width is not UNSET:
            field_dict["width"] = width

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        approach_deg = d.pop("approach_deg", UNSET)

        position = cast(list[float], d.pop("position", UNSET))

        speed = d.pop("speed", UNSET)

        width = d.pop("width", UNSET)

        palm_spec = cls(
            approach_deg=approach_deg,
            position=position,
            speed=speed,
            width=width,
        )

        return palm_spec
