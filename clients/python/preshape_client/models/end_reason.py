from enum import StrEnum


class EndReason(StrEnum):
    CONTACT = "contact"
    FINGERS_MET = "fingers_met"
    MAX_TIME = "max_time"
    OBJECT_AT_WALL = "object_at_wall"
    UNSTABLE = "unstable"

    def __str__(self) -> str:
        return str(self.value)
