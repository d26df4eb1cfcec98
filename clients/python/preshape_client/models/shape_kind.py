from enum import StrEnum


class ShapeKind(StrEnum):
    CIRCLE = "circle"
    POLYGON = "polygon"
    RECTANGLE = "rectangle"

    def __str__(self) -> str:
        return str(self.value)
