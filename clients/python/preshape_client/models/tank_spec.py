from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="TankSpec")


@_attrs_define
class TankSpec:
    """The tank `[0, width] x [0, height]` (m), default 1 x 1.

    Attributes:
        height (float | Unset):  Default: 1.0.
        periodic_x (bool | Unset): (ours) Periodic in x instead of closed by side walls: the water leaving at `x =
            width` comes back at `x = 0`, for validation channels (plane Poiseuille and Couette flows). Default false; no
            hand and no free surface in a periodic tank.
        width (float | Unset):  Default: 1.0.
    """

    height: float | Unset = 1.0
    periodic_x: bool | Unset = UNSET
    width: float | Unset = 1.0

    def to_dict(self) -> dict[str, Any]:
        height = self.height

        periodic_x = self.periodic_x

        width = self.width

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if height is not UNSET:
            field_dict["height"] = height
        if periodic_x is not UNSET:
            field_dict["periodic_x"] = periodic_x
        if width is not UNSET:
            field_dict["width"] = width

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        height = d.pop("height", UNSET)

        periodic_x = d.pop("periodic_x", UNSET)

        width = d.pop("width", UNSET)

        tank_spec = cls(
            height=height,
            periodic_x=periodic_x,
            width=width,
        )

        return tank_spec
