add_library(tpd_io toml_reader.cpp case_file.cpp case_reading.cpp particles_section.cpp walls_section.cpp
            heat_sections.cpp stages_section.cpp series_writer.cpp series_reader.cpp frames_writer.cpp frames_index.cpp frames_reader.cpp h5.cpp
            checkpoint_file.cpp checkpoint_bytes.cpp case_checks.cpp initial_packing.cpp)
target_link_libraries(tpd_io PUBLIC tpd_mechanics tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json
                      tpd_hdf5)
