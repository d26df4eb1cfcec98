from http import HTTPStatus
from typing import Any

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.approach_answer import ApproachAnswer
from ...models.approach_answer_3d import ApproachAnswer3D
from ...models.approach_request import ApproachRequest
from ...models.approach_request_3d import ApproachRequest3D
from ...models.problem import Problem
from ...types import Response


def _get_kwargs(
    *,
    body: ApproachRequest | ApproachRequest3D,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/v1/approach",
    }

    if isinstance(body, ApproachRequest):
        _kwargs["json"] = body.to_dict()
    else:
        _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> ApproachAnswer | ApproachAnswer3D | Problem | None:
    if response.status_code == 200:

        def _parse_response_200(data: object) -> ApproachAnswer | ApproachAnswer3D:
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_approach_response_type_0 = ApproachAnswer.from_dict(data)

                return componentsschemas_approach_response_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            if not isinstance(data, dict):
                raise TypeError()
            componentsschemas_approach_response_type_1 = ApproachAnswer3D.from_dict(data)

            return componentsschemas_approach_response_type_1

        response_200 = _parse_response_200(response.json())

        return response_200

    if response.status_code == 400:
        response_400 = Problem.from_dict(response.json())

        return response_400

    if response.status_code == 413:
        response_413 = Problem.from_dict(response.json())

        return response_413

    if response.status_code == 415:
        response_415 = Problem.from_dict(response.json())

        return response_415

    if response.status_code == 422:
        response_422 = Problem.from_dict(response.json())

        return response_422

    if response.status_code == 503:
        response_503 = Problem.from_dict(response.json())

        return response_503

    if response.status_code == 504:
        response_504 = Problem.from_dict(response.json())

        return response_504

    if client.raise_on_unexpected_status:
        raise errors.UnexpectedStatus(response.status_code, response.content)
    else:
        return None


def _build_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> Response[ApproachAnswer | ApproachAnswer3D | Problem]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: AuthenticatedClient | Client,
    body: ApproachRequest | ApproachRequest3D,
) -> Response[ApproachAnswer | ApproachAnswer3D | Problem]:
    """Palm pose and aperture for a preshape that give the desired moment (2D) or moment vector (3D,
    dimension 3), re-simulated

    Args:
        body (ApproachRequest | ApproachRequest3D): `POST /v1/approach`'s body: a 2D question, or
            (since 0.4.12) a 3D one (`"dimension": 3`); the OpenAPI document's schema only, as
            `PreshapeBody`.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ApproachAnswer | ApproachAnswer3D | Problem]
    """

    kwargs = _get_kwargs(
        body=body,
    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)


def sync(
    *,
    client: AuthenticatedClient | Client,
    body: ApproachRequest | ApproachRequest3D,
) -> ApproachAnswer | ApproachAnswer3D | Problem | None:
    """Palm pose and aperture for a preshape that give the desired moment (2D) or moment vector (3D,
    dimension 3), re-simulated

    Args:
        body (ApproachRequest | ApproachRequest3D): `POST /v1/approach`'s body: a 2D question, or
            (since 0.4.12) a 3D one (`"dimension": 3`); the OpenAPI document's schema only, as
            `PreshapeBody`.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ApproachAnswer | ApproachAnswer3D | Problem
    """

    return sync_detailed(
        client=client,
        body=body,
    ).parsed


async def asyncio_detailed(
    *,
    client: AuthenticatedClient | Client,
    body: ApproachRequest | ApproachRequest3D,
) -> Response[ApproachAnswer | ApproachAnswer3D | Problem]:
    """Palm pose and aperture for a preshape that give the desired moment (2D) or moment vector (3D,
    dimension 3), re-simulated

    Args:
        body (ApproachRequest | ApproachRequest3D): `POST /v1/approach`'s body: a 2D question, or
            (since 0.4.12) a 3D one (`"dimension": 3`); the OpenAPI document's schema only, as
            `PreshapeBody`.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ApproachAnswer | ApproachAnswer3D | Problem]
    """

    kwargs = _get_kwargs(
        body=body,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    *,
    client: AuthenticatedClient | Client,
    body: ApproachRequest | ApproachRequest3D,
) -> ApproachAnswer | ApproachAnswer3D | Problem | None:
    """Palm pose and aperture for a preshape that give the desired moment (2D) or moment vector (3D,
    dimension 3), re-simulated

    Args:
        body (ApproachRequest | ApproachRequest3D): `POST /v1/approach`'s body: a 2D question, or
            (since 0.4.12) a 3D one (`"dimension": 3`); the OpenAPI document's schema only, as
            `PreshapeBody`.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ApproachAnswer | ApproachAnswer3D | Problem
    """

    return (
        await asyncio_detailed(
            client=client,
            body=body,
        )
    ).parsed
