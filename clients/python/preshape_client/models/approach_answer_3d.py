from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

if TYPE_CHECKING:
    from ..models.finger_answer import FingerAnswer
    from ..models.model_info import ModelInfo
    from ..models.palm_3d_spec import Palm3DSpec
    from ..models.search_3d_report import Search3DReport
    from ..models.validation_3d import Validation3D


T = TypeVar("T", bound="ApproachAnswer3D")


@_attrs_define
class ApproachAnswer3D:
    """The answer to a 3D approach question: where the palm starts and how the hand is opened.

    Attributes:
        aperture (float): The fingertips' opening across the palm at the start (m): the fingers' side's mean tip less
            the thumb's side's.
        dimension (int):
        extrapolated (list[str]): The question's inputs outside the surrogate's training ranges.
        extrapolation (bool):
        fingers (list[FingerAnswer]): Every finger's joints in that preshape, in the model's order.
        model (ModelInfo):
        palm (Palm3DSpec): The palm: a box from the wrist point along the approach direction, and its pose.
        search (Search3DReport):
        validation (Validation3D): The 3D proof of an answer.
    """

    aperture: float
    dimension: int
    extrapolated: list[str]
    extrapolation: bool
    fingers: list[FingerAnswer]
    model: ModelInfo
    palm: Palm3DSpec
    search: Search3DReport
    validation: Validation3D
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        aperture = self.aperture

        dimension = self.dimension

        extrapolated = self.extrapolated

        extrapolation = self.extrapolation

        fingers = []
        for fingers_item_data in self.fingers:
            fingers_item = fingers_item_data.to_dict()
            fingers.append(fingers_item)

        model = self.model.to_dict()

        palm = self.palm.to_dict()

        search = self.search.to_dict()

        validation = self.validation.to_dict()

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "aperture": aperture,
                "dimension": dimension,
                "extrapolated": extrapolated,
                "extrapolation": extrapolation,
                "fingers": fingers,
                "model": model,
                "palm": palm,
                "search": search,
                "validation": validation,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.finger_answer import FingerAnswer  # noqa: PLC0415
        from ..models.model_info import ModelInfo  # noqa: PLC0415
        from ..models.palm_3d_spec import Palm3DSpec  # noqa: PLC0415
        from ..models.search_3d_report import Search3DReport  # noqa: PLC0415
        from ..models.validation_3d import Validation3D  # noqa: PLC0415

        d = dict(src_dict)
        aperture = d.pop("aperture")

        dimension = d.pop("dimension")

        extrapolated = cast(list[str], d.pop("extrapolated"))

        extrapolation = d.pop("extrapolation")

        fingers = []
        _fingers = d.pop("fingers")
        for fingers_item_data in _fingers:
            fingers_item = FingerAnswer.from_dict(fingers_item_data)

            fingers.append(fingers_item)

        model = ModelInfo.from_dict(d.pop("model"))

        palm = Palm3DSpec.from_dict(d.pop("palm"))

        search = Search3DReport.from_dict(d.pop("search"))

        validation = Validation3D.from_dict(d.pop("validation"))

        approach_answer_3d = cls(
            aperture=aperture,
            dimension=dimension,
            extrapolated=extrapolated,
            extrapolation=extrapolation,
            fingers=fingers,
            model=model,
            palm=palm,
            search=search,
            validation=validation,
        )

        approach_answer_3d.additional_properties = d
        return approach_answer_3d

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
