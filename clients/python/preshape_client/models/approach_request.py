from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..models.mode import Mode
from ..models.preset import Preset
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.desired import Desired
    from ..models.hand_geometry import HandGeometry
    from ..models.object_spec import ObjectSpec
    from ..models.preshape import Preshape


T = TypeVar("T", bound="ApproachRequest")


@_attrs_define
class ApproachRequest:
    """
    Attributes:
        desired (Desired):
        object_ (ObjectSpec): The object. Which size fields apply depends on `shape`; a field of another shape is an
            error.
        preshape (Preshape):
        correct_spacing (float | None | Unset): As in a preshape request (since 0.4.5).
        hand (HandGeometry | None | Unset):
        k (int | None | Unset): Candidates simulated in the search modes (default 2).
        mode (Mode | None | Unset): As in a preshape request.
        preset (None | Preset | Unset): The preset the answer is proven at; by default the one the model's samples were
            simulated at.
        refine_budget_s (float | None | Unset): Wall time (s) the refinement of `search+refine` may spend (default:
            none).
        refine_tolerance (float | None | Unset): The relative miss at which `search+refine` stops refining (default
            0.02).
    """

    desired: Desired
    object_: ObjectSpec
    preshape: Preshape
    correct_spacing: float | None | Unset = UNSET
    hand: HandGeometry | None | Unset = UNSET
    k: int | None | Unset = UNSET
    mode: Mode | None | Unset = UNSET
    preset: None | Preset | Unset = UNSET
    refine_budget_s: float | None | Unset = UNSET
    refine_tolerance: float | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.hand_geometry import HandGeometry  # noqa: PLC0415

        desired = self.desired.to_dict()

        object_ = self.object_.to_dict()

        preshape = self.preshape.to_dict()

        correct_spacing: float | None | Unset
        if isinstance(self.correct_spacing, Unset):
            correct_spacing = UNSET
        else:
            correct_spacing = self.correct_spacing

        hand: dict[str, Any] | None | Unset
        if isinstance(self.hand, Unset):
            hand = UNSET
        elif isinstance(self.hand, HandGeometry):
            hand = self.hand.to_dict()
        else:
            hand = self.hand

        k: int | None | Unset
        if isinstance(self.k, Unset):
            k = UNSET
        else:
            k = self.k

        mode: None | str | Unset
        if isinstance(self.mode, Unset):
            mode = UNSET
        elif isinstance(self.mode, Mode):
            mode = self.mode.value
        else:
            mode = self.mode

        preset: None | str | Unset
        if isinstance(self.preset, Unset):
            preset = UNSET
        elif isinstance(self.preset, Preset):
            preset = self.preset.value
        else:
            preset = self.preset

        refine_budget_s: float | None | Unset
        if isinstance(self.refine_budget_s, Unset):
            refine_budget_s = UNSET
        else:
            refine_budget_s = self.refine_budget_s

        refine_tolerance: float | None | Unset
        if isinstance(self.refine_tolerance, Unset):
            refine_tolerance = UNSET
        else:
            refine_tolerance = self.refine_tolerance

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "desired": desired,
                "object": object_,
                "preshape": preshape,
            }
        )
        if correct_spacing is not UNSET:
            field_dict["correct_spacing"] = correct_spacing
        if hand is not UNSET:
            field_dict["hand"] = hand
        if k is not UNSET:
            field_dict["k"] = k
        if mode is not UNSET:
            field_dict["mode"] = mode
        if preset is not UNSET:
            field_dict["preset"] = preset
        if refine_budget_s is not UNSET:
            field_dict["refine_budget_s"] = refine_budget_s
        if refine_tolerance is not UNSET:
            field_dict["refine_tolerance"] = refine_tolerance

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.desired import Desired  # noqa: PLC0415
        from ..models.hand_geometry import HandGeometry  # noqa: PLC0415
        from ..models.object_spec import ObjectSpec  # noqa: PLC0415
        from ..models.preshape import Preshape  # noqa: PLC0415

        d = dict(src_dict)
        desired = Desired.from_dict(d.pop("desired"))

        object_ = ObjectSpec.from_dict(d.pop("object"))

        preshape = Preshape.from_dict(d.pop("preshape"))

        def _parse_correct_spacing(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        correct_spacing = _parse_correct_spacing(d.pop("correct_spacing", UNSET))

        def _parse_hand(data: object) -> HandGeometry | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                hand_type_0 = HandGeometry.from_dict(data)

                return hand_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(HandGeometry | None | Unset, data)

        hand = _parse_hand(d.pop("hand", UNSET))

        def _parse_k(data: object) -> int | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        k = _parse_k(d.pop("k", UNSET))

        def _parse_mode(data: object) -> Mode | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                mode_type_0 = Mode(data)

                return mode_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(Mode | None | Unset, data)

        mode = _parse_mode(d.pop("mode", UNSET))

        def _parse_preset(data: object) -> None | Preset | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                preset_type_0 = Preset(data)

                return preset_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Preset | Unset, data)

        preset = _parse_preset(d.pop("preset", UNSET))

        def _parse_refine_budget_s(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        refine_budget_s = _parse_refine_budget_s(d.pop("refine_budget_s", UNSET))

        def _parse_refine_tolerance(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        refine_tolerance = _parse_refine_tolerance(d.pop("refine_tolerance", UNSET))

        approach_request = cls(
            desired=desired,
            object_=object_,
            preshape=preshape,
            correct_spacing=correct_spacing,
            hand=hand,
            k=k,
            mode=mode,
            preset=preset,
            refine_budget_s=refine_budget_s,
            refine_tolerance=refine_tolerance,
        )

        return approach_request
