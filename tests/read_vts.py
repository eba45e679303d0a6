#!/usr/bin/python3
"""Reads a unifsi .pvd collection with VTK's own readers (python3-vtk9) and
prints what ParaView would see, for tests/test_fields_output.cpp to compare:

  frames N
  frame K t=T file=F cells=C points=P
  point D i: x y z            (the point displacement, every point)
  cell NAME i: v...           (every cell array, every cell)
  node i: x y z               (the point coordinates)

Exit status 2 if a file cannot be read."""
import sys
from vtkmodules.vtkIOXML import vtkXMLStructuredGridReader

def main(pvd):
    import xml.etree.ElementTree as ET, os
    root = ET.parse(pvd).getroot()
    sets = root.findall("./Collection/DataSet")
    print("frames", len(sets))
    base = os.path.dirname(pvd)
    for k, ds in enumerate(sets):
        f = os.path.join(base, ds.get("file"))
        reader = vtkXMLStructuredGridReader()
        reader.SetFileName(f)
        reader.Update()
        if reader.GetErrorCode() != 0:
            sys.exit(2)
        g = reader.GetOutput()
        if g.GetNumberOfCells() == 0:
            sys.exit(2)
        print("frame %d t=%.17g file=%s cells=%d points=%d dims=%s" % (
            k, float(ds.get("timestep")), ds.get("file"), g.GetNumberOfCells(), g.GetNumberOfPoints(),
            "x".join(str(d) for d in g.GetDimensions())))
        fd = g.GetFieldData().GetArray("TimeValue")
        if fd is not None:
            print("time %.17g" % fd.GetValue(0))
        pd = g.GetPointData().GetArray("D")
        for i in range(g.GetNumberOfPoints()):
            print("point D %d: %s" % (i, " ".join("%.17g" % v for v in pd.GetTuple3(i))))
            print("node %d: %s" % (i, " ".join("%.17g" % v for v in g.GetPoint(i))))
        cd = g.GetCellData()
        for a in range(cd.GetNumberOfArrays()):
            arr = cd.GetArray(a)
            for i in range(g.GetNumberOfCells()):
                t = arr.GetTuple(i)
                print("cell %s %d: %s" % (arr.GetName(), i, " ".join("%.17g" % v for v in t)))

if __name__ == "__main__":
    main(sys.argv[1])
