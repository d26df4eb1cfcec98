"""Contains all the data models used in inputs/outputs"""

from .activated import Activated
from .approach_answer import ApproachAnswer
from .approach_request import ApproachRequest
from .body_velocity import BodyVelocity
from .candidate_report import CandidateReport
from .compliance_spec import ComplianceSpec
from .correction_view import CorrectionView
from .deformation import Deformation
from .desired import Desired
from .diagnostics import Diagnostics
from .end_reason import EndReason
from .fluid_spec import FluidSpec
from .generate_job import GenerateJob
from .hand_geometry import HandGeometry
from .hand_spec import HandSpec
from .hand_summary import HandSummary
from .health import Health
from .instability_report import InstabilityReport
from .job_list import JobList
from .job_state import JobState
from .job_view import JobView
from .kernel_kind import KernelKind
from .loads_3d_sample import Loads3DSample
from .map_kind import MapKind
from .method import Method
from .mode import Mode
from .model_info import ModelInfo
from .model_list import ModelList
from .model_view import ModelView
from .motion import Motion
from .numerics_spec import NumericsSpec
from .object_spec import ObjectSpec
from .openapi_response_200 import OpenapiResponse200
from .palm_answer import PalmAnswer
from .palm_spec import PalmSpec
from .particle_counts import ParticleCounts
from .picture import Picture
from .pose import Pose
from .preset import Preset
from .preset_error import PresetError
from .preshape import Preshape
from .preshape_answer import PreshapeAnswer
from .preshape_request import PreshapeRequest
from .problem import Problem
from .progress import Progress
from .readiness import Readiness
from .refine_report import RefineReport
from .resolution import Resolution
from .rotation import Rotation
from .scene_outline import SceneOutline
from .scene_spec import SceneSpec
from .search_report import SearchReport
from .series import Series
from .shape_kind import ShapeKind
from .simulated import Simulated
from .simulated_3d import Simulated3D
from .simulated_timings import SimulatedTimings
from .tank_spec import TankSpec
from .tendency import Tendency
from .tendency_3d import Tendency3D
from .test_metrics import TestMetrics
from .test_metrics_r2 import TestMetricsR2
from .test_metrics_rmse import TestMetricsRmse
from .train_job import TrainJob
from .validation import Validation

__all__ = (
    "Activated",
    "ApproachAnswer",
    "ApproachRequest",
    "BodyVelocity",
    "CandidateReport",
    "ComplianceSpec",
    "CorrectionView",
    "Deformation",
    "Desired",
    "Diagnostics",
    "EndReason",
    "FluidSpec",
    "GenerateJob",
    "HandGeometry",
    "HandSpec",
    "HandSummary",
    "Health",
    "InstabilityReport",
    "JobList",
    "JobState",
    "JobView",
    "KernelKind",
    "Loads3DSample",
    "MapKind",
    "Method",
    "Mode",
    "ModelInfo",
    "ModelList",
    "ModelView",
    "Motion",
    "NumericsSpec",
    "ObjectSpec",
    "OpenapiResponse200",
    "PalmAnswer",
    "PalmSpec",
    "ParticleCounts",
    "Picture",
    "Pose",
    "Preset",
    "PresetError",
    "Preshape",
    "PreshapeAnswer",
    "PreshapeRequest",
    "Problem",
    "Progress",
    "Readiness",
    "RefineReport",
    "Resolution",
    "Rotation",
    "SceneOutline",
    "SceneSpec",
    "SearchReport",
    "Series",
    "ShapeKind",
    "Simulated",
    "Simulated3D",
    "SimulatedTimings",
    "TankSpec",
    "Tendency",
    "Tendency3D",
    "TestMetrics",
    "TestMetricsR2",
    "TestMetricsRmse",
    "TrainJob",
    "Validation",
)
