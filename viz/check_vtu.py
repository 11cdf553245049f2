#!/usr/bin/python3
"""Read an mdsph PVD series with python3-vtk9 and report its files, times and point arrays.

usage: /usr/bin/python3 viz/check_vtu.py OUT/particles.pvd [--require a,b,c]

Exits 1 if a file cannot be read or a required array is missing (default: the arrays an MD
scene provides: id kind velocity force mass potential_energy stress von_mises).
"""
import os
import sys
import xml.etree.ElementTree as ET

from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader

DEFAULT = ["id", "kind", "velocity", "force", "mass", "potential_energy", "stress", "von_mises"]


def main(argv):
    if len(argv) < 2:
        print(__doc__)
        return 2
    pvd = argv[1]
    required = DEFAULT
    if len(argv) == 4 and argv[2] == "--require":
        required = [a for a in argv[3].split(",") if a]
    folder = os.path.dirname(pvd)
    datasets = ET.parse(pvd).getroot().find("Collection").findall("DataSet")
    if not datasets:
        print(f"{pvd}: no data sets")
        return 1
    ok = True
    for ds in datasets:
        path = os.path.join(folder, ds.get("file"))
        reader = vtkXMLUnstructuredGridReader()
        reader.SetFileName(path)
        reader.Update()
        grid = reader.GetOutput()
        pd = grid.GetPointData()
        arrays = {pd.GetArrayName(k): pd.GetArray(k).GetNumberOfComponents()
                  for k in range(pd.GetNumberOfArrays())}
        missing = [a for a in required if a not in arrays]
        ok = ok and not missing and grid.GetNumberOfPoints() >= 0
        print(f"t = {float(ds.get('timestep')):10.4f} ps  {ds.get('file')}: "
              f"{grid.GetNumberOfPoints()} points, arrays "
              + " ".join(f"{n}({c})" for n, c in arrays.items())
              + (f"  MISSING {missing}" if missing else ""))
    print("all files read, all required arrays present" if ok else "FAILED")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
