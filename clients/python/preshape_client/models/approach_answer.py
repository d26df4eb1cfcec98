from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.model_info import ModelInfo
    from ..models.palm_answer import PalmAnswer
    from ..models.search_report import SearchReport
    from ..models.validation import Validation


T = TypeVar("T", bound="ApproachAnswer")


@_attrs_define
class ApproachAnswer:
    """
    Attributes:
        aperture (float):
        extrapolated (list[str]):
        extrapolation (bool):
        joints_deg (list[float]):
        model (ModelInfo):
        palm (PalmAnswer):
        search (SearchReport): How an answer was found: the candidates, each with its simulated moment, and the choice.
        validation (Validation): The re-simulation of an answer.
    """

    aperture: float
    extrapolated: list[str]
    extrapolation: bool
    joints_deg: list[float]
    model: ModelInfo
    palm: PalmAnswer
    search: SearchReport
    validation: Validation
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        aperture = self.aperture

        extrapolated = self.extrapolated

        extrapolation = self.extrapolation

        joints_deg = self.joints_deg

        model = self.model.to_dict()

        palm = self.palm.to_dict()

        search = self.search.to_dict()

        validation = self.validation.to_dict()

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "aperture": aperture,
                "extrapolated": extrapolated,
                "extrapolation": extrapolation,
                "joints_deg": joints_deg,
                "model": model,
                "palm": palm,
                "search": search,
                "validation": validation,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.model_info import ModelInfo  # noqa: PLC0415
        from ..models.palm_answer import PalmAnswer  # noqa: PLC0415
        from ..models.search_report import SearchReport  # noqa: PLC0415
        from ..models.validation import Validation  # noqa: PLC0415

        d = dict(src_dict)
        aperture = d.pop("aperture")

        extrapolated = cast(list[str], d.pop("extrapolated"))

        extrapolation = d.pop("extrapolation")

        joints_deg = cast(list[float], d.pop("joints_deg"))

        model = ModelInfo.from_dict(d.pop("model"))

        palm = PalmAnswer.from_dict(d.pop("palm"))

        search = SearchReport.from_dict(d.pop("search"))

        validation = Validation.from_dict(d.pop("validation"))

        approach_answer = cls(
            aperture=aperture,
            extrapolated=extrapolated,
            extrapolation=extrapolation,
            joints_deg=joints_deg,
            model=model,
            palm=palm,
            search=search,
            validation=validation,
        )

        approach_answer.additional_properties = d
        return approach_answer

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
