"""vtkSLIMReader / vtkSLIMWriter through the vtkslim package: a .slim2t file generated
here is read (values, tree structure, orientation policy), written as .vtp, .slim2 and
.slim2t and read back, and a bad file gives an empty output and a clear message."""

import pathlib
import struct
import sys
import tempfile

import vtkslim
from vtkslim.vtkSLIMCore import vtkSLIMTree
from vtkslim.vtkSLIMIO import vtkSLIMReader, vtkSLIMWriter

# Records: centre, a0..a9, R, 1-based parent (-1: root), user[0] (error). Record 0 is a
# root with two children (records 1, 2); record 3 a second root with child 4.
RECORDS = [
    (0.0, 0.0, 0.0) + (1, 1, 1, 0, 0, 0, 0, 0, 0, -1) + (2.0, -1, 0.5),
    (0.5, 0.0, 0.0) + (0, 0, 0, 0, 0, 0, 1, 0, 0, 0) + (0.5, 1, 0.0),
    (-0.5, 0.0, 0.0) + (0, 0, 0, 0, 0, 0, -1, 0, 0, 0) + (0.5, 1, 0.0),
    (9.0, 1.0, -1.0) + (0, 0, 0, 0, 0, 0, 0, 1, 0, 0.25) + (1.0, -1, 0.125),
    (9.25, 1.0, -1.0) + (0, 0, 0, 0, 0, 0, 0, 1, 0, 0) + (0.5, 4, 0.0),
]


def slim2t_bytes(degree=-2):
    data = struct.pack("<3i", degree, len(RECORDS), 1)
    for record in RECORDS:
        data += struct.pack("<16f", *record)
    return data


class Quiet:
    """Observes ErrorEvent / WarningEvent so VTK prints nothing; counts them."""

    def __init__(self, obj):
        self.errors = 0
        self.warnings = 0
        obj.AddObserver("ErrorEvent", self.on_error)
        obj.AddObserver("WarningEvent", self.on_warning)

    def on_error(self, obj, event):
        self.errors += 1

    def on_warning(self, obj, event):
        self.warnings += 1


def read(path, **options):
    reader = vtkSLIMReader()
    quiet = Quiet(reader)
    reader.SetFileName(path)
    for name, value in options.items():
        getattr(reader, "Set" + name)(value)
    reader.Update()
    return reader, quiet


def check_tree(tree, what):
    problem = vtkSLIMTree.Check(tree)
    assert problem == "", "%s: %s" % (what, problem)
    assert tree.GetNumberOfPoints() == 5, what
    assert vtkSLIMTree.GetNumberOfRoots(tree) == 2, what
    assert vtkSLIMTree.GetNumberOfLeaves(tree) == 3, what
    assert vtkSLIMTree.GetMaximumLevel(tree) == 1, what


def main():
    assert "vtkSLIMIO" in vtkslim.__all__
    with tempfile.TemporaryDirectory() as tmp:
        folder = pathlib.Path(tmp)
        source = folder / "small.slim2t"
        source.write_bytes(slim2t_bytes())

        # Read (a pathlib.Path is accepted as a file name).
        reader, quiet = read(source)
        tree = reader.GetOutput()
        assert quiet.errors == 0 and quiet.warnings == 0, reader.GetErrorMessage()
        assert reader.GetErrorMessage() == ""
        assert reader.GetFormatRead() == vtkSLIMReader.FORMAT_SLIM2T
        assert reader.GetFileDegree() == -2
        assert reader.GetNumberOfNodes() == 5 and reader.GetNumberOfLeaves() == 3
        assert reader.GetNumberOfRoots() == 2 and reader.GetNumberOfLevels() == 2
        check_tree(tree, "read")
        # Breadth first: roots 0 (record 0) and 1 (record 3), then records 1, 2, 4.
        pd = tree.GetPointData()
        parents = [int(pd.GetArray("Parent").GetComponent(i, 0)) for i in range(5)]
        assert parents == [-1, -1, 0, 0, 1], parents
        assert tree.GetPoint(1) == (9.0, 1.0, -1.0)
        coefficients = pd.GetArray("Coefficients")
        assert [coefficients.GetComponent(1, k) for k in range(10)] == list(RECORDS[3][3:13])
        assert pd.GetArray("Radius").GetComponent(4, 0) == 0.5
        assert pd.GetArray("Error").GetComponent(1, 0) == 0.125
        assert vtkSLIMTree.IsOriented(tree), ".slim2t is oriented by default"
        degree = tree.GetFieldData().GetArray(vtkSLIMReader.FileDegreeArrayName())
        assert degree.GetComponent(0, 0) == -2
        reader.SetOrientationToFromFile()
        reader.Update()
        assert not vtkSLIMTree.IsOriented(reader.GetOutput()), "FromFile: degree -2"
        reader.SetOrientationToDefault()
        reader.Update()

        # Write .vtp, .slim2 and .slim2t, read each back.
        for name in ("tree.vtp", "tree.slim2", "tree.slim2t"):
            writer = vtkSLIMWriter()
            wquiet = Quiet(writer)
            writer.SetInputData(reader.GetOutput())
            writer.SetFileName(str(folder / name))
            assert writer.Write() == 1 and wquiet.errors == 0, writer.GetErrorMessage()
            back, bquiet = read(str(folder / name))
            assert bquiet.errors == 0, back.GetErrorMessage()
            check_tree(back.GetOutput(), name)
        # Written breadth first (records 0, 3, 1, 2, 4) with the parent ids renumbered,
        # and the file's -2 kept.
        order, parent_ids = [0, 3, 1, 2, 4], [-1, -1, 1, 1, 2]
        expected = struct.pack("<3i", -2, 5, 1)
        for k, record in enumerate(order):
            values = list(RECORDS[record])
            values[14] = parent_ids[k]
            expected += struct.pack("<16f", *values)
        assert (folder / "tree.slim2t").read_bytes() == expected, \
            ".slim2t written back: breadth-first records, same values"

        # A bad file: one error, an empty output, the reason.
        bad = folder / "bad.slim2t"
        bad.write_bytes(slim2t_bytes()[:-7])
        reader, quiet = read(str(bad))
        assert quiet.errors == 1, quiet.errors
        assert reader.GetOutput().GetNumberOfPoints() == 0
        message = reader.GetErrorMessage()
        assert message.startswith(str(bad)) and "truncated" in message, message

        # The writer refuses an invalid tree and leaves the existing file intact.
        before = (folder / "tree.vtp").read_bytes()
        writer = vtkSLIMWriter()
        wquiet = Quiet(writer)
        writer.SetInputData(reader.GetOutput())  # the empty output of the failed read
        writer.SetFileName(str(folder / "tree.vtp"))
        assert writer.Write() == 0 and wquiet.errors == 1
        assert "not a valid SLIM tree" in writer.GetErrorMessage(), writer.GetErrorMessage()
        assert (folder / "tree.vtp").read_bytes() == before
    print("vtkSLIMReader / vtkSLIMWriter from Python: OK")
    return 0


if __name__ == "__main__":
    sys.exit(main())
