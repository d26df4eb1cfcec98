#!/usr/bin/env bash
# Regenerates the Python client from the service's OpenAPI document:
#   clients/python/regenerate.sh
# It writes the document the binary serves to clients/python/openapi.json (a test checks that
# this copy is the current one), generates the client with openapi-python-client (pinned, so
# the same document gives the same code), and replaces the generated parts only: the package
# `preshape_client/`, `setup.py` and `pyproject.toml`. This README and `tests/` are ours.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
generator="openapi-python-client==0.29.1"
if ! python3 -m pip show openapi-python-client 2>/dev/null | grep -q '^Version: 0.29.1$'; then
  python3 -m pip install -q "$generator"
fi
cargo run --quiet --release --manifest-path "$repo/Cargo.toml" -- openapi --out "$here/openapi.json"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
(cd "$work" && openapi-python-client generate --path "$here/openapi.json" \
   --config "$here/openapi-python-client.yaml" --meta setup --output-path "$work/out")
rm -rf "$here/preshape_client"
cp -r "$work/out/preshape_client" "$here/preshape_client"
cp "$work/out/setup.py" "$work/out/pyproject.toml" "$here/"
echo "regenerated $here/preshape_client from $here/openapi.json"
