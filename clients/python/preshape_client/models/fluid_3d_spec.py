from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="Fluid3DSpec")


@_attrs_define
class Fluid3DSpec:
    """The water, filling the tank.

    Attributes:
        density (float | Unset): kg/m^3, default 1000. Default: 1000.0.
        spacing (float | Unset): The grid's cell size (m), default 0.01. Default: 0.01.
        viscosity (float | Unset): Kinematic viscosity (m^2/s), default 0 (as the 2D datasets). Default: 0.0.
    """

    density: float | Unset = 1000.0
    spacing: float | Unset = 0.01
    viscosity: float | Unset = 0.0

    def to_dict(self) -> dict[str, Any]:
        density = self.density

        spacing = self.spacing

        viscosity = self.viscosity

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if density is not UNSET:
            field_dict["density"] = density
        if spacing is not UNSET:
            field_dict["spacing"] = spacing
        if viscosity is not UNSET:
            field_dict["viscosity"] = viscosity

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        density = d.pop("density", UNSET)

        spacing = d.pop("spacing", UNSET)

        viscosity = d.pop("viscosity", UNSET)

        fluid_3d_spec = cls(
            density=density,
            spacing=spacing,
            viscosity=viscosity,
        )

        return fluid_3d_spec
