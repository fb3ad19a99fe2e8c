# Volume and particle exporters beside the PLY frames (output.export, wisp export).
target_sources(wisp PRIVATE
)
