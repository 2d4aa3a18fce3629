# Type stubs of the dta module (docs/python.md), for editors and type checkers. Installed beside
# the module; python/tests/test_stub.py checks that every public name of the module is here.
from typing import Any, Dict, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str
CAPABILITIES: Tuple[str, ...]

ArrayLike = npt.ArrayLike
Result = Dict[str, Any]

def data_dir() -> str: ...
def capability_names(bits: int) -> str: ...

class Scenario:
    @staticmethod
    def load(path: str, area: Optional[Tuple[float, float]] = ...) -> Scenario: ...
    @staticmethod
    def parse(text: str, name: str = ..., area: Optional[Tuple[float, float]] = ...) -> Scenario: ...
    def to_text(self) -> str: ...
    def write(self, path: str) -> None: ...
    @property
    def name(self) -> str: ...
    @property
    def area(self) -> Tuple[float, float]: ...
    @property
    def robots(self) -> Dict[str, np.ndarray]: ...
    @property
    def tasks(self) -> Dict[str, np.ndarray]: ...
    @property
    def num_robots(self) -> int: ...
    @property
    def num_tasks(self) -> int: ...

def generate(
    tasks: Union[int, Sequence[int]],
    robots: Union[int, Sequence[int]],
    family: str,
    *,
    central: bool = ...,
    count: int = ...,
    seed: int = ...,
    area: Optional[Tuple[float, float]] = ...,
) -> List[Scenario]: ...

class Options:
    def __init__(
        self,
        *,
        config: Optional[str] = ...,
        set: Optional[Mapping[str, float]] = ...,
        weights: Optional[Sequence[float]] = ...,
        m: Optional[float] = ...,
        s: Optional[float] = ...,
        d_max: Optional[float] = ...,
        normalize_weights: bool = ...,
        max_cycles: Optional[int] = ...,
        endurance: Optional[float] = ...,
        message_loss: Optional[float] = ...,
        private_transmissions: bool = ...,
        early_stop: bool = ...,
        comm_range: Optional[float] = ...,
        central_range: Optional[float] = ...,
        allocator_options: Optional[Mapping[str, Union[int, float, str]]] = ...,
    ) -> None: ...
    @property
    def weights(self) -> Tuple[float, float, float, float]: ...
    @property
    def m(self) -> float: ...
    @property
    def s(self) -> float: ...
    @property
    def proximity(self) -> str: ...
    @property
    def d_max(self) -> float: ...
    @property
    def max_cycles(self) -> int: ...
    @property
    def endurance(self) -> float: ...
    @property
    def message_loss(self) -> float: ...
    @property
    def early_stop(self) -> bool: ...
    @property
    def comm_range(self) -> float: ...
    @property
    def central_range(self) -> float: ...

def run(
    scenario: Scenario,
    allocator: Union[str, Allocator] = ...,
    options: Optional[Options] = ...,
    *,
    run_seed: int = ...,
    **kwargs: Any,
) -> Result: ...
def run_many(
    jobs: Sequence[Tuple[Scenario, str]],
    options: Optional[Options] = ...,
    *,
    run_seed: int = ...,
    threads: int = ...,
    **kwargs: Any,
) -> List[Result]: ...
def run_columns() -> List[str]: ...
def allocator_names() -> Dict[str, Dict[str, Any]]: ...

# allocators written in Python (docs/python.md#writing-an-allocator-in-python)
class AllocatorError(RuntimeError): ...

class RunInfo:
    @property
    def scenario(self) -> Scenario: ...
    @property
    def options(self) -> Options: ...
    @property
    def run_seed(self) -> int: ...
    @property
    def suitability(self) -> np.ndarray: ...
    @property
    def rarity(self) -> np.ndarray: ...

class ViewTask:
    id: int
    x: float
    y: float
    priority: int
    capabilities: int
    appear_time: float
    suitable: bool
    status: str
    claimed_by: Optional[int]
    def __init__(
        self,
        id: int,
        x: float,
        y: float,
        priority: int,
        capabilities: int,
        appear_time: float,
        suitable: bool,
        status: str,
        claimed_by: Optional[int],
    ) -> None: ...

class ViewMessage:
    type: str
    sender: Union[int, str]
    task: Optional[int]
    value: float
    def __init__(self, type: str, sender: Union[int, str], task: Optional[int], value: float) -> None: ...

class RobotView:
    robot: int
    cycle: int
    x: float
    y: float
    energy: float
    speed: float
    capabilities: int
    target: Optional[int]
    tasks: List[ViewTask]
    active: List[ViewTask]
    inbox: List[ViewMessage]
    neighbours: List[int]
    def __init__(
        self,
        robot: int,
        cycle: int,
        x: float,
        y: float,
        energy: float,
        speed: float,
        capabilities: int,
        target: Optional[int],
        tasks: List[ViewTask],
        active: List[ViewTask],
        inbox: List[ViewMessage],
        neighbours: List[int],
    ) -> None: ...
    def send(self, type: str, task: int, to: Optional[int] = ..., value: float = ...) -> None: ...

class Allocator:
    name: str
    neighbours: bool
    def start(self, run: RunInfo) -> None: ...
    def decide(self, view: RobotView) -> Optional[int]: ...

# the exact solvers (docs/solvers.md)
def knapsack(
    profits: ArrayLike, weights: ArrayLike, capacity: int, *, node_limit: int = ..., time_limit: float = ...
) -> Result: ...
def multiple_knapsack(
    profits: ArrayLike,
    weights: ArrayLike,
    capacities: ArrayLike,
    allowed: Optional[ArrayLike] = ...,
    *,
    node_limit: int = ...,
    time_limit: float = ...,
) -> Result: ...
def linear_assignment(cost: ArrayLike, forbidden: Optional[ArrayLike] = ..., *, maximize: bool = ...) -> Result: ...
