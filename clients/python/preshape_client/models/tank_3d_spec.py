from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="Tank3DSpec")


@_attrs_define
class Tank3DSpec:
    """The tank: a closed box from the origin to `[width, height, depth]` (m), default 0.6 m each way (the object's size
    times three).

        Attributes:
            depth (float | Unset):  Default: 0.6.
            height (float | Unset):  Default: 0.6.
            width (float | Unset):  Default: 0.6.
    """

    depth: float | Unset = 0.6
    height: float | Unset = 0.6
    width: float | Unset = 0.6

    def to_dict(self) -> dict[str, Any]:
        depth = self.depth

        height = self.height

        width = self.width

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if depth is not UNSET:
            field_dict["depth"] = depth
        if height is not UNSET:
            field_dict["height"] = height
        if width is not UNSET:
            field_dict["width"] = width

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        depth = d.pop("depth", UNSET)

        height = d.pop("height", UNSET)

        width = d.pop("width", UNSET)

        tank_3d_spec = cls(
            depth=depth,
            height=height,
            width=width,
        )

        return tank_3d_spec
