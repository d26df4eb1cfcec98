from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.miss_3d import Miss3D


T = TypeVar("T", bound="Proof3DView")


@_attrs_define
class Proof3DView:
    """One simulation of the answer's search and refinement.

    Attributes:
        source (str): `search`, `refine N` (at the search's cell), `finer N` (at the proof's) or, with `finer_steps`
            `reaim`, `reaim N` (at the search's cell, aimed at the desired vector less the cells' offset that the last
            `finer` run measured).
        spacing (float):
        wall_time_s (float):
        mean_moment (list[float] | None | Unset):
        miss (Miss3D | None | Unset):
        note (None | str | Unset): Why the run is not usable, when it is not.
    """

    source: str
    spacing: float
    wall_time_s: float
    mean_moment: list[float] | None | Unset = UNSET
    miss: Miss3D | None | Unset = UNSET
    note: None | str | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.miss_3d import Miss3D  # noqa: PLC0415

        source = self.source

        spacing = self.spacing

        wall_time_s = self.wall_time_s

        mean_moment: list[float] | None | Unset
        if isinstance(self.mean_moment, Unset):
            mean_moment = UNSET
        elif isinstance(self.mean_moment, list):
            mean_moment = self.mean_moment

        else:
            mean_moment = self.mean_moment

        miss: dict[str, Any] | None | Unset
        if isinstance(self.miss, Unset):
            miss = UNSET
        elif isinstance(self.miss, Miss3D):
            miss = self.miss.to_dict()
        else:
            miss = self.miss

        note: None | str | Unset
        if isinstance(self.note, Unset):
            note = UNSET
        else:
            note = self.note

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "source": source,
                "spacing": spacing,
                "wall_time_s": wall_time_s,
            }
        )
        if mean_moment is not UNSET:
            field_dict["mean_moment"] = mean_moment
        if miss is not UNSET:
            field_dict["miss"] = miss
        if note is not UNSET:
            field_dict["note"] = note

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.miss_3d import Miss3D  # noqa: PLC0415

        d = dict(src_dict)
        source = d.pop("source")

        spacing = d.pop("spacing")

        wall_time_s = d.pop("wall_time_s")

        def _parse_mean_moment(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                mean_moment_type_0 = cast(list[float], data)

                return mean_moment_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        mean_moment = _parse_mean_moment(d.pop("mean_moment", UNSET))

        def _parse_miss(data: object) -> Miss3D | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                miss_type_0 = Miss3D.from_dict(data)

                return miss_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(Miss3D | None | Unset, data)

        miss = _parse_miss(d.pop("miss", UNSET))

        def _parse_note(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        note = _parse_note(d.pop("note", UNSET))

        proof_3d_view = cls(
            source=source,
            spacing=spacing,
            wall_time_s=wall_time_s,
            mean_moment=mean_moment,
            miss=miss,
            note=note,
        )

        proof_3d_view.additional_properties = d
        return proof_3d_view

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
