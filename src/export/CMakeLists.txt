# Volume and particle exporters beside the PLY frames (output.export, wisp export).
target_sources(wisp PRIVATE
  export_frame.cpp
  vdb.cpp
  vtk.cpp
)
target_link_libraries(wisp PRIVATE OpenVDB::openvdb)
