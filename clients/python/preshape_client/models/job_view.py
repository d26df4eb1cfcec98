from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from ..models.job_state import JobState
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.generate_job import GenerateJob
    from ..models.progress import Progress
    from ..models.train_job import TrainJob


T = TypeVar("T", bound="JobView")


@_attrs_define
class JobView:
    """A job: its request as accepted (defaults filled in), where it is and what it made.

    Attributes:
        created (str): When the job was accepted and last changed (RFC 3339, UTC).
        id (int):
        kind (str): `generate` or `train`.
        params (GenerateJob | TrainJob): `POST /v1/jobs` body, told apart by its `kind`; stored with the job as
            accepted, defaults filled in, so that a job resumed after a restart runs exactly what was asked.
        progress (Progress): Samples simulated (generation) or epochs run (training), of how many.
        state (JobState): Where a job is: `queued -> running -> succeeded | failed | cancelled`, with `cancelling`
            between `running` and `cancelled` while the work in flight finishes.
        updated (str):
        message (None | str | Unset): Why a job failed or was cancelled, when it did.
        result (Any | Unset): What a finished job made: a generation's `{dataset, samples, counts}`, a training's
            `{model, map, activated, test_metrics, epochs}`; null until then.
    """

    created: str
    id: int
    kind: str
    params: GenerateJob | TrainJob
    progress: Progress
    state: JobState
    updated: str
    message: None | str | Unset = UNSET
    result: Any | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        from ..models.generate_job import GenerateJob  # noqa: PLC0415

        created = self.created

        id = self.id

        kind = self.kind

        params: dict[str, Any]
        if isinstance(self.params, GenerateJob):
            params = self.params.to_dict()
        else:
            params = self.params.to_dict()

        progress = self.progress.to_dict()

        state = self.state.value

        updated = self.updated

        message: None | str | Unset
        if isinstance(self.message, Unset):
            message = UNSET
        else:
            message = self.message

        result = self.result

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "created": created,
                "id": id,
                "kind": kind,
                "params": params,
                "progress": progress,
                "state": state,
                "updated": updated,
            }
        )
        if message is not UNSET:
            field_dict["message"] = message
        if result is not UNSET:
            field_dict["result"] = result

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.generate_job import GenerateJob  # noqa: PLC0415
        from ..models.progress import Progress  # noqa: PLC0415
        from ..models.train_job import TrainJob  # noqa: PLC0415

        d = dict(src_dict)
        created = d.pop("created")

        id = d.pop("id")

        kind = d.pop("kind")

        def _parse_params(data: object) -> GenerateJob | TrainJob:
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_job_request_generate_job = GenerateJob.from_dict(data)

                return componentsschemas_job_request_generate_job
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            if not isinstance(data, dict):
                raise TypeError()
            componentsschemas_job_request_train_job = TrainJob.from_dict(data)

            return componentsschemas_job_request_train_job

        params = _parse_params(d.pop("params"))

        progress = Progress.from_dict(d.pop("progress"))

        state = JobState(d.pop("state"))

        updated = d.pop("updated")

        def _parse_message(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        message = _parse_message(d.pop("message", UNSET))

        result = d.pop("result", UNSET)

        job_view = cls(
            created=created,
            id=id,
            kind=kind,
            params=params,
            progress=progress,
            state=state,
            updated=updated,
            message=message,
            result=result,
        )

        job_view.additional_properties = d
        return job_view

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
