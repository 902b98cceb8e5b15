"""VTK's own XML PolyData reader (Debian python3-vtk9) for the checks that open our .vtp
files: check_vtp.py, check_main_job_vtp.py, check_sigterm.py. A missing VTK ends the
calling check with the package to install (its tests are always registered)."""
import os
import sys

try:
    from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: F401 (re-exported)
    from vtkmodules.vtkCommonCore import vtkCommand
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
except ImportError as e:
    sys.exit(f"{os.path.basename(sys.argv[0])}: VTK's Python reader is missing ({e}); install python3-vtk9 "
             "(tools/ensure-deps)")


def read(path):
    """The PolyData of path; any error or warning VTK reports fails the check."""
    messages = []
    r = vtkXMLPolyDataReader()
    for ev in (vtkCommand.ErrorEvent, vtkCommand.WarningEvent):
        r.AddObserver(ev, lambda obj, e: messages.append(e))
    r.SetFileName(path)
    r.Update()
    assert not messages and not r.GetErrorCode(), f"{path}: VTK reported {messages or r.GetErrorCode()}"
    return r.GetOutput()
