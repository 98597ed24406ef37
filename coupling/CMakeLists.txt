add_library(tpd_coupling scene.cpp schedule.cpp stages.cpp health_check.cpp stop_request.cpp thermal_setup.cpp expansion.cpp operator_split.cpp checkpoint.cpp scene_order.cpp frame_heat.cpp)
target_link_libraries(tpd_coupling PUBLIC tpd_io tpd_mechanics tpd_thermal)
