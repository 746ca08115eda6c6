"""Compatibility shim: the old ``app/common.py``, now split by job.

Import from the modules named after what they hold instead:

- ``preferences``  PARAM_PATH, preferences()
- ``properties``   PROP_* bits, add_property()
- ``proxy``        ProxyBase, proxy_type(), MOTION_TYPES, is_motion()
- ``recompute``    STATUS_OK, set_status(), set_invalid(), replace_shape(), is_valid(),
  progress()
- ``t_range``      require_t_range(), initial_t_range()
- ``transforms``   placement_to_rt(), rt_to_placement(), is_identity(),
  transform_curve(), transform_surface(), flatten()
- ``links``        container_placement(), linked_shape(), link_sub_items()

This module only re-exports the same objects; it goes once nothing imports it.
"""
from .preferences import PARAM_PATH, preferences  # noqa: F401
from .properties import PROP_READONLY, PROP_OUTPUT, PROP_NORECOMPUTE, add_property  # noqa: F401
from .proxy import ProxyBase, proxy_type, MOTION_TYPES, is_motion  # noqa: F401
from .recompute import (STATUS_OK, set_status, set_invalid, replace_shape,  # noqa: F401
                        is_valid, progress)
from .t_range import require_t_range, initial_t_range  # noqa: F401
from .transforms import (placement_to_rt, rt_to_placement, is_identity,  # noqa: F401
                         transform_curve, transform_surface, flatten)
from .links import container_placement, linked_shape, link_sub_items  # noqa: F401
