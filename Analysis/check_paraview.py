"""Opens a run's run.xdmf in ParaView (run it with `pvbatch Analysis/check_paraview.py RUN/run.xdmf`;
Debian packages paraview and python3-paraview) and prints what each XDMF reader sees: points, cells,
time steps and point arrays. Exits 1 when the XDMF reader finds no points."""
import sys

import paraview.simple as pv


def main():
    path = sys.argv[1]
    found = 0
    for name in ("XDMFReader", "Xdmf3ReaderT"):
        make = getattr(pv, name)
        reader = make(FileNames=[path]) if name == "XDMFReader" else make(FileName=[path])
        reader.UpdatePipeline()
        info = reader.GetDataInformation()
        arrays = [reader.PointData.GetArray(k).GetName() for k in range(len(reader.PointData))]
        print(f"{name}: {info.GetNumberOfPoints()} points, {info.GetNumberOfCells()} cells, "
              f"{len(reader.TimestepValues)} time steps, point arrays {arrays}")
        if name == "XDMFReader":
            found = info.GetNumberOfPoints()
    return 0 if found > 0 else 1


if __name__ == "__main__":
    sys.exit(main())
