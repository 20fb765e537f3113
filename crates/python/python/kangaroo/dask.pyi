from typing import Any, Dict, Optional

from . import Model, PathLike

def run_shard(index: int, count: int, model: Optional[Model], study: Dict[str, Any]) -> Dict[str, bytes]: ...
def ensemble(
    client: Any,
    out: PathLike,
    model: Optional[Model] = ...,
    shards: Optional[int] = ...,
    threads_per_shard: int = ...,
    **study: Any,
) -> Dict[str, Any]: ...
