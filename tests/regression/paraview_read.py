# What ParaView's own XDMF readers see in a file, for paraview_read_test.cpp:
#   pvbatch --no-mpi --disable-registry paraview_read.py READER FILE.xdmf
# READER is XDMFReader (ParaView's "XDMF Reader") or Xdmf3ReaderS. Reads
# every time step and prints one line, "paraview_read: " and a JSON object:
# the time values and, per step, each block's name, cell and point counts,
# its cell and point arrays (name: tuples) and its first and last point.
# The test compares them with the files and fails on any other output.
import json
import sys

from paraview import servermanager
from paraview.simple import XDMFReader, Xdmf3ReaderS


def blocks(data):
    out = []
    it = data.NewIterator()
    it.InitTraversal()
    while not it.IsDoneWithTraversal():
        block = it.GetCurrentDataObject()
        meta = it.GetCurrentMetaData()
        name = meta.Get(data.NAME()) if meta.Has(data.NAME()) else ""
        points = block.GetPoints()
        n = block.GetNumberOfPoints()
        out.append({
            "name": name,
            "cells": block.GetNumberOfCells(),
            "points": n,
            "cell_arrays": {block.GetCellData().GetArrayName(i): block.GetCellData().GetArray(i).GetNumberOfTuples()
                            for i in range(block.GetCellData().GetNumberOfArrays())},
            "point_arrays": {block.GetPointData().GetArrayName(i): block.GetPointData().GetArray(i).GetNumberOfTuples()
                             for i in range(block.GetPointData().GetNumberOfArrays())},
            "first_point": list(points.GetPoint(0)) if n else [],
            "last_point": list(points.GetPoint(n - 1)) if n else [],
        })
        it.GoToNextItem()
    return out


def main():
    reader_name, path = sys.argv[1], sys.argv[2]
    if reader_name == "XDMFReader":
        reader = XDMFReader(FileNames=[path])
    elif reader_name == "Xdmf3ReaderS":
        reader = Xdmf3ReaderS(FileName=[path])
    else:
        raise SystemExit("paraview_read.py: unknown reader '%s'" % reader_name)
    reader.UpdatePipelineInformation()
    times = list(reader.TimestepValues) if reader.TimestepValues else []
    steps = []
    for t in times or [0.0]:
        reader.UpdatePipeline(t)
        steps.append({"time": t, "blocks": blocks(servermanager.Fetch(reader))})
    print("paraview_read: " + json.dumps({"times": times, "steps": steps}), flush=True)


main()
