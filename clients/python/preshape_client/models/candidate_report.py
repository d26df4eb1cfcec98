from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.palm_answer import PalmAnswer


T = TypeVar("T", bound="CandidateReport")


@_attrs_define
class CandidateReport:
    """
    Attributes:
        joints_deg (list[float]):
        palm (PalmAnswer):
        source (str): Where a candidate answer came from; written as `mlp`, `tandem`, `search`, `search from mlp`,
            `search from tandem` or `refine N` (the N-th simulation of the refinement).
        abs_error (float | None | Unset):
        note (None | str | Unset):
        predicted_moment_z (float | None | Unset): What the forward surrogate predicted (not simulated); null for the
            plain MLP mode.
        predicted_std (float | None | Unset):
        simulated_moment_z (float | None | Unset): What the simulator gave.
    """

    joints_deg: list[float]
    palm: PalmAnswer
    source: str
    abs_error: float | None | Unset = UNSET
    note: None | str | Unset = UNSET
    predicted_moment_z: float | None | Unset = UNSET
    predicted_std: float | None | Unset = UNSET
    simulated_moment_z: float | None | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        joints_deg = self.joints_deg

        palm = self.palm.to_dict()

        source = self.source

        abs_error: float | None | Unset
        if isinstance(self.abs_error, Unset):
            abs_error = UNSET
        else:
            abs_error = self.abs_error

        note: None | str | Unset
        if isinstance(self.note, Unset):
            note = UNSET
        else:
            note = self.note

        predicted_moment_z: float | None | Unset
        if isinstance(self.predicted_moment_z, Unset):
            predicted_moment_z = UNSET
        else:
            predicted_moment_z = self.predicted_moment_z

        predicted_std: float | None | Unset
        if isinstance(self.predicted_std, Unset):
            predicted_std = UNSET
        else:
            predicted_std = self.predicted_std

        simulated_moment_z: float | None | Unset
        if isinstance(self.simulated_moment_z, Unset):
            simulated_moment_z = UNSET
        else:
            simulated_moment_z = self.simulated_moment_z

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "joints_deg": joints_deg,
                "palm": palm,
                "source": source,
            }
        )
        if abs_error is not UNSET:
            field_dict["abs_error"] = abs_error
        if note is not UNSET:
            field_dict["note"] = note
        if predicted_moment_z is not UNSET:
            field_dict["predicted_moment_z"] = predicted_moment_z
        if predicted_std is not UNSET:
            field_dict["predicted_std"] = predicted_std
        if simulated_moment_z is not UNSET:
            field_dict["simulated_moment_z"] = simulated_moment_z

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.palm_answer import PalmAnswer  # noqa: PLC0415

        d = dict(src_dict)
        joints_deg = cast(list[float], d.pop("joints_deg"))

        palm = PalmAnswer.from_dict(d.pop("palm"))

        source = d.pop("source")

        def _parse_abs_error(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        abs_error = _parse_abs_error(d.pop("abs_error", UNSET))

        def _parse_note(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        note = _parse_note(d.pop("note", UNSET))

        def _parse_predicted_moment_z(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        predicted_moment_z = _parse_predicted_moment_z(d.pop("predicted_moment_z", UNSET))

        def _parse_predicted_std(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        predicted_std = _parse_predicted_std(d.pop("predicted_std", UNSET))

        def _parse_simulated_moment_z(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        simulated_moment_z = _parse_simulated_moment_z(d.pop("simulated_moment_z", UNSET))

        candidate_report = cls(
            joints_deg=joints_deg,
            palm=palm,
            source=source,
            abs_error=abs_error,
            note=note,
            predicted_moment_z=predicted_moment_z,
            predicted_std=predicted_std,
            simulated_moment_z=simulated_moment_z,
        )

        candidate_report.additional_properties = d
        return candidate_report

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
