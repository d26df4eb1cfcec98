from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.desired_3d import Desired3D
    from ..models.object_3d_spec import Object3DSpec
    from ..models.preshape_3d_family import Preshape3DFamily


T = TypeVar("T", bound="ApproachRequest3D")


@_attrs_define
class ApproachRequest3D:
    """A 3D approach question.

    Attributes:
        desired (Desired3D):
        dimension (int): 3: a 3D question (contract section 8).
        object_ (Object3DSpec): The object (default: the 0.2 m cube in the middle of the default tank).
        preshape (Preshape3DFamily): The preshape an approach question closes: one of the approach map's families.
        proof_spacing (float | None | Unset): As in the 3D preshape question: the cell (m) the answer is proven at
            (default 0.005).
        refine_tolerance (float | None | Unset): The relative miss at which the refinement stops (default 0.02).
    """

    desired: Desired3D
    dimension: int
    object_: Object3DSpec
    preshape: Preshape3DFamily
    proof_spacing: float | None | Unset = UNSET
    refine_tolerance: float | None | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        desired = self.desired.to_dict()

        dimension = self.dimension

        object_ = self.object_.to_dict()

        preshape = self.preshape.to_dict()

        proof_spacing: float | None | Unset
        if isinstance(self.proof_spacing, Unset):
            proof_spacing = UNSET
        else:
            proof_spacing = self.proof_spacing

        refine_tolerance: float | None | Unset
        if isinstance(self.refine_tolerance, Unset):
            refine_tolerance = UNSET
        else:
            refine_tolerance = self.refine_tolerance

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "desired": desired,
                "dimension": dimension,
                "object": object_,
                "preshape": preshape,
            }
        )
        if proof_spacing is not UNSET:
            field_dict["proof_spacing"] = proof_spacing
        if refine_tolerance is not UNSET:
            field_dict["refine_tolerance"] = refine_tolerance

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.desired_3d import Desired3D  # noqa: PLC0415
        from ..models.object_3d_spec import Object3DSpec  # noqa: PLC0415
        from ..models.preshape_3d_family import Preshape3DFamily  # noqa: PLC0415

        d = dict(src_dict)
        desired = Desired3D.from_dict(d.pop("desired"))

        dimension = d.pop("dimension")

        object_ = Object3DSpec.from_dict(d.pop("object"))

        preshape = Preshape3DFamily.from_dict(d.pop("preshape"))

        def _parse_proof_spacing(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        proof_spacing = _parse_proof_spacing(d.pop("proof_spacing", UNSET))

        def _parse_refine_tolerance(data: object) -> float | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        refine_tolerance = _parse_refine_tolerance(d.pop("refine_tolerance", UNSET))

        approach_request_3d = cls(
            desired=desired,
            dimension=dimension,
            object_=object_,
            preshape=preshape,
            proof_spacing=proof_spacing,
            refine_tolerance=refine_tolerance,
        )

        return approach_request_3d
