# proto/: the foothold.v1 wire API (+ grpc.health.v1 for clients), generated with protoc and
# grpc_cpp_plugin into the build tree, compiled into foothold_proto.
set(_proto_files
  foothold/v1/common.proto
  foothold/v1/registry.proto
  foothold/v1/maps.proto
  foothold/v1/planner.proto
  foothold/v1/artifacts.proto
  grpc/health/v1/health.proto)
set(_gen_dir ${CMAKE_CURRENT_BINARY_DIR}/gen)
file(MAKE_DIRECTORY ${_gen_dir})

set(_sources)
set(_headers)
foreach(_proto ${_proto_files})
  get_filename_component(_dir ${_proto} DIRECTORY)
  get_filename_component(_stem ${_proto} NAME_WE)
  set(_base ${_gen_dir}/${_dir}/${_stem})
  set(_out ${_base}.pb.cc ${_base}.pb.h ${_base}.grpc.pb.cc ${_base}.grpc.pb.h)
  add_custom_command(
    OUTPUT ${_out}
    COMMAND protobuf::protoc
      --proto_path=${CMAKE_CURRENT_SOURCE_DIR}
      --cpp_out=${_gen_dir}
      --grpc_out=${_gen_dir}
      --plugin=protoc-gen-grpc=$<TARGET_FILE:gRPC::grpc_cpp_plugin>
      ${CMAKE_CURRENT_SOURCE_DIR}/${_proto}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${_proto} ${_proto_files}
    COMMENT "protoc ${_proto}"
    VERBATIM)
  list(APPEND _sources ${_base}.pb.cc ${_base}.grpc.pb.cc)
  list(APPEND _headers ${_base}.pb.h ${_base}.grpc.pb.h)
endforeach()

# Generated code: no foothold_strict here.
add_library(foothold_proto STATIC ${_sources} ${_headers})
add_library(foothold::proto ALIAS foothold_proto)
set_target_properties(foothold_proto PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME proto)
target_include_directories(foothold_proto PUBLIC
  $<BUILD_INTERFACE:${_gen_dir}>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(foothold_proto PUBLIC protobuf::libprotobuf gRPC::grpc++)

install(TARGETS foothold_proto EXPORT footholdTargets ARCHIVE DESTINATION lib)
install(DIRECTORY ${_gen_dir}/ DESTINATION include FILES_MATCHING PATTERN "*.h")
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION share/foothold/proto
        FILES_MATCHING PATTERN "*.proto")
