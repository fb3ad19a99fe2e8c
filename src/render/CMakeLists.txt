# The offline volume renderer: part of the wisp library, so that `wisp run`
# renders frames as it writes them (output.render).
target_sources(wisp PRIVATE
)
