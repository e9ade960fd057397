"""A scene against config/scene.schema.json, as the workflow checks it before any job."""

import jsonschema


def first_error(scene, schema):
    """(JSON pointer, message) of the first violation in key order, or None."""
    errors = sorted(jsonschema.Draft7Validator(schema).iter_errors(scene), key=lambda e: list(e.path))
    if not errors:
        return None
    e = errors[0]
    return "".join(f"/{p}" for p in e.path) or "/", e.message
