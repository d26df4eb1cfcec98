from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="FluidSpec")


@_attrs_define
class FluidSpec:
    """The water.

    Attributes:
        body_force (list[float] | None | Unset): (ours) A uniform body acceleration on the water (m/s^2), e.g. the
            pressure gradient that drives a channel flow; default `null` (none).
        density (float | Unset): Rest density rho0 (kg/m^3), default 1000. Default: 1000.0.
        fill_height (float | None | Unset): Water depth (m) with air above, a free surface and gravity; `null` (default)
            fills the tank (no free surface, no gravity).
        region (list[float] | None | Unset): `[x_min, y_min, x_max, y_max]`: fill only this box with water, with a free
            surface and gravity (a dam break); default `null`; not together with `fill_height`.
        spacing (float | Unset): Initial particle spacing (m), the resolution; default 0.01. Default: 0.01.
        viscosity (float | Unset): Kinematic viscosity (m^2/s), default 0 (inviscid; artificial viscosity only).
            Default: 0.0.
    """

    body_force: list[float] | None | Unset = UNSET
    density: float | Unset = 1000.0
    fill_height: float | None | Unset = UNSET
    region: list[float] | None | Unset = UNSET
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

        fill_height: float | None | Unset
        if isinstance(self.fill_height, Unset):
            fill_height = UNSET
        else:
            fill_height = self.fill_height

        region: list[float] | None | Unset
        if isinstance(self.region, Unset):
            region = UNSET
        elif isinstance(self.region, list):
            region = self.region

        else:
            region = self.region

        spacing = self.spacing

        viscosity = self.viscosity

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if body_force is not UNSET:
            field_dict["body_force"] = body_force
        if density is not UNSET:
            field_dict["density"] = density
        if fill_height is not UNSET:
            field_dict["fill_height"] = fill_height
        if region is not UNSET:
            field_dict["region"] = region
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

        def _parse_fill_height(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        fill_height = _parse_fill_height(d.pop("fill_height", UNSET))

        def _parse_region(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                region_type_0 = cast(list[float], data)

                return region_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        region = _parse_region(d.pop("region", UNSET))

        spacing = d.pop("spacing", UNSET)

        viscosity = d.pop("viscosity", UNSET)

        fluid_spec = cls(
            body_force=body_force,
            density=density,
            fill_height=fill_height,
            region=region,
            spacing=spacing,
            viscosity=viscosity,
        )

        return fluid_spec
