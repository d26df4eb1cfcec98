from http import HTTPStatus
from typing import Any

import httpx

from ... import errors
from ...client import AuthenticatedClient, Client
from ...models.problem import Problem
from ...models.scene_3d_spec import Scene3DSpec
from ...models.scene_outline import SceneOutline
from ...models.scene_outline_3d import SceneOutline3D
from ...models.scene_spec import SceneSpec
from ...types import Response


def _get_kwargs(
    *,
    body: Scene3DSpec | SceneSpec,
) -> dict[str, Any]:
    headers: dict[str, Any] = {}

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/v1/outline",
    }

    if isinstance(body, SceneSpec):
        _kwargs["json"] = body.to_dict()
    else:
        _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs


def _parse_response(
    *, client: AuthenticatedClient | Client, response: httpx.Response
) -> Problem | SceneOutline | SceneOutline3D | None:
    if response.status_code == 200:

        def _parse_response_200(data: object) -> SceneOutline | SceneOutline3D:
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                componentsschemas_outline_answer_type_0 = SceneOutline.from_dict(data)

                return componentsschemas_outline_answer_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            if not isinstance(data, dict):
                raise TypeError()
            componentsschemas_outline_answer_type_1 = SceneOutline3D.from_dict(data)

            return componentsschemas_outline_answer_type_1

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
) -> Response[Problem | SceneOutline | SceneOutline3D]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: AuthenticatedClient | Client,
    body: Scene3DSpec | SceneSpec,
) -> Response[Problem | SceneOutline | SceneOutline3D]:
    """A scene's tank, object and hand at the start as polygons (m), or a 3D scene's faces, from the
    simulator's geometry, checked as /v1/simulate checks it

    Args:
        body (Scene3DSpec | SceneSpec): `POST /v1/simulate`'s body: a 2D scene (contract section
            2) or, since 0.4.9, a 3D one (section 2a, `"dimension": 3`). The OpenAPI document's schema
            only (since 0.4.11; it named the 2D scene alone before): the handler tells them apart by
            `dimension`.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | SceneOutline | SceneOutline3D]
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
    body: Scene3DSpec | SceneSpec,
) -> Problem | SceneOutline | SceneOutline3D | None:
    """A scene's tank, object and hand at the start as polygons (m), or a 3D scene's faces, from the
    simulator's geometry, checked as /v1/simulate checks it

    Args:
        body (Scene3DSpec | SceneSpec): `POST /v1/simulate`'s body: a 2D scene (contract section
            2) or, since 0.4.9, a 3D one (section 2a, `"dimension": 3`). The OpenAPI document's schema
            only (since 0.4.11; it named the 2D scene alone before): the handler tells them apart by
            `dimension`.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | SceneOutline | SceneOutline3D
    """

    return sync_detailed(
        client=client,
        body=body,
    ).parsed


async def asyncio_detailed(
    *,
    client: AuthenticatedClient | Client,
    body: Scene3DSpec | SceneSpec,
) -> Response[Problem | SceneOutline | SceneOutline3D]:
    """A scene's tank, object and hand at the start as polygons (m), or a 3D scene's faces, from the
    simulator's geometry, checked as /v1/simulate checks it

    Args:
        body (Scene3DSpec | SceneSpec): `POST /v1/simulate`'s body: a 2D scene (contract section
            2) or, since 0.4.9, a 3D one (section 2a, `"dimension": 3`). The OpenAPI document's schema
            only (since 0.4.11; it named the 2D scene alone before): the handler tells them apart by
            `dimension`.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[Problem | SceneOutline | SceneOutline3D]
    """

    kwargs = _get_kwargs(
        body=body,
    )

    response = await client.get_async_httpx_client().request(**kwargs)

    return _build_response(client=client, response=response)


async def asyncio(
    *,
    client: AuthenticatedClient | Client,
    body: Scene3DSpec | SceneSpec,
) -> Problem | SceneOutline | SceneOutline3D | None:
    """A scene's tank, object and hand at the start as polygons (m), or a 3D scene's faces, from the
    simulator's geometry, checked as /v1/simulate checks it

    Args:
        body (Scene3DSpec | SceneSpec): `POST /v1/simulate`'s body: a 2D scene (contract section
            2) or, since 0.4.9, a 3D one (section 2a, `"dimension": 3`). The OpenAPI document's schema
            only (since 0.4.11; it named the 2D scene alone before): the handler tells them apart by
            `dimension`.

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Problem | SceneOutline | SceneOutline3D
    """

    return (
        await asyncio_detailed(
            client=client,
            body=body,
        )
    ).parsed
