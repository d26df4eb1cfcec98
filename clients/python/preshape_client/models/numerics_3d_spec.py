from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="Numerics3DSpec")


@_attrs_define
class Numerics3DSpec:
    """How a 3D scene is stepped.

    Attributes:
        cfl (float | None | Unset): The CFL number, in (0, 0.5] as in 2D; absent: 0.5.
        grid_shift (list[float] | None | Unset): Where the grid falls on the scene (since 0.4.17): the grid centres a
            cell on the object's centre moved by these shares of a cell along x, y and z, each 0 to 1 (a whole cell is the
            unshifted grid); absent: none. The same scene on shifted grids measures how much a result owes to where the
            cells fall (docs/3d.md, "Where the scene falls on the grid").
    """

    cfl: float | None | Unset = UNSET
    grid_shift: list[float] | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        cfl: float | None | Unset
        if isinstance(self.cfl, Unset):
            cfl = UNSET
        else:
            cfl = self.cfl

        grid_shift: list[float] | None | Unset
        if isinstance(self.grid_shift, Unset):
            grid_shift = UNSET
        elif isinstance(self.grid_shift, list):
            grid_shift = self.grid_shift

        else:
            grid_shift = self.grid_shift

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if cfl is not UNSET:
            field_dict["cfl"] = cfl
        if grid_shift is not UNSET:
            field_dict["grid_shift"] = grid_shift

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)

        def _parse_cfl(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        cfl = _parse_cfl(d.pop("cfl", UNSET))

        def _parse_grid_shift(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                grid_shift_type_0 = cast(list[float], data)

                return grid_shift_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        grid_shift = _parse_grid_shift(d.pop("grid_shift", UNSET))

        numerics_3d_spec = cls(
            cfl=cfl,
            grid_shift=grid_shift,
        )

        return numerics_3d_spec
