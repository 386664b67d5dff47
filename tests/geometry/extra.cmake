# The geometry tests also load whole configs (configs/*.toml, imported CML cases)
# through the config system, as `hdisim check` does, and import CML cases (cml system).
target_link_libraries(${target} PRIVATE hdisim_config hdisim_cml)
