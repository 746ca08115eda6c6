"""Compatibility shim: the old ``gui/common.py``, now split by job.

Import from the modules named after what they hold instead:

- ``resources``        ROOT, ICON_DIR, UI_DIR, icon_path(), load_ui()
- ``messages``         DIALOGS, MESSAGES, message(), report_unexpected(), guarded(),
  status_ok(), status_of()
- ``selection``        motions_in(), split_selection(), require_motions(), is_shape_source()
- ``motion_choosers``  fill_motion_combo(), combo_motion(), fill_motion_and_range(),
  chosen_motion(), checked_range(), t_from_slider(), slider_from_t()
- ``commands``         DocumentCommand
- ``task_panels``      ACTIVE, TaskPanel, show_panel()
- ``view_providers``   ViewProviderBase, EditableViewProvider

The re-exported objects are the same ones (``MESSAGES`` and ``ACTIVE`` are shared);
``DIALOGS`` lives in ``messages`` only: reading or assigning ``common.DIALOGS`` reads
or assigns ``messages.DIALOGS``.  This module goes once nothing imports it.
"""
import sys
import types

from RationalMotion.app.common import is_motion, proxy_type, STATUS_OK  # noqa: F401
from . import messages as _messages
from .resources import ROOT, ICON_DIR, UI_DIR, icon_path, load_ui  # noqa: F401
from .messages import (MESSAGES, message, report_unexpected, guarded,  # noqa: F401
                       status_ok, status_of)
from .selection import motions_in, split_selection, require_motions, is_shape_source  # noqa: F401
from .motion_choosers import (fill_motion_combo, combo_motion,  # noqa: F401
                              fill_motion_and_range, chosen_motion, checked_range,
                              t_from_slider, slider_from_t)
from .commands import DocumentCommand  # noqa: F401
from .task_panels import ACTIVE, TaskPanel, show_panel  # noqa: F401
from .view_providers import ViewProviderBase, EditableViewProvider  # noqa: F401


class _Shim(types.ModuleType):
    """``DIALOGS`` is forwarded to ``messages``, the one place ``message`` reads."""

    @property
    def DIALOGS(self):
        return _messages.DIALOGS

    @DIALOGS.setter
    def DIALOGS(self, value):
        _messages.DIALOGS = value


sys.modules[__name__].__class__ = _Shim
