from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="Fluid3DSpec")


@_attrs_define
class Fluid3DSpec:
    """The water, filling the tank.

    Attributes:
        body_force (list[float] | None | Unset): (ours, since 0.4.16) A uniform acceleration on the water alone (m/s^2),
            as the 2D scene's: its pressure gradient pushes a free object as buoyancy would; default `null` (none).
        density (float | Unset): kg/m^3, default 1000. Default: 1000.0.
        spacing (float | Unset): The grid's cell size (m), default 0.01. Default: 0.01.
        viscosity (float | Unset): Kinematic viscosity (m^2/s), default 0 (as the 2D datasets). Default: 0.0.
    """

    body_force: list[float] | None | Unset = UNSET
    density: float | Unset = 1000.0
    spacing: float | Unset = 0.01
    viscosity: float | Unset = 0.0

    def to_dict(self) -> dict[str, Any]:
        body_force: list[float] | None | Unset
        if isinstance(self.body_force, Unset):
            body_force = UNSET
        elif isinstance(self.body_force, list):
            body_force = self.body_force

        else:
            body_force = self.body_force

        density = self.density

        spacing = self.spacing

        viscosity = self.viscosity

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if body_force is not UNSET:
            field_dict["body_force"] = body_force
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

        def _parse_body_force(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                body_force_type_0 = cast(list[float], data)

                return body_force_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        body_force = _parse_body_force(d.pop("body_force", UNSET))

        density = d.pop("density", UNSET)

        spacing = d.pop("spacing", UNSET)

        viscosity = d.pop("viscosity", UNSET)

        fluid_3d_spec = cls(
            body_force=body_force,
            density=density,
            spacing=spacing,
            viscosity=viscosity,
        )

        return fluid_3d_spec
