# Operators report mvcs's failures to the artist instead of raising: every expected
# failure (an mvcs error, a file that does not parse, a file system error) becomes
# self.report({'ERROR'}, message) and the operator is cancelled.
import functools

from .mvcs_cli import MvcsError
from .obj_io import ObjError


def reports_errors(execute):
    @functools.wraps(execute)
    def wrapped(self, context):
        try:
            return execute(self, context)
        except (MvcsError, ObjError, OSError) as e:
            self.report({"ERROR"}, str(e))
            context.scene.mvcs.last_report = str(e)
            return {"CANCELLED"}
    return wrapped
