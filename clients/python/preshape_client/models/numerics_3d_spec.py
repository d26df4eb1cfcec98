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
    """

    cfl: float | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        cfl: float | None | Unset
        if isinstance(self.cfl, Unset):
            cfl = UNSET
        else:
            cfl = self.cfl

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if cfl is not UNSET:
            field_dict["cfl"] = cfl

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

        numerics_3d_spec = cls(
            cfl=cfl,
        )

        return numerics_3d_spec
