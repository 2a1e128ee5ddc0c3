// The CL_* name table and ClError's one-line message.
#include "cl/error.hpp"

#include <CL/cl.h>

namespace clr {

const char* cl_error_name(int code) {
  switch (code) {
#define CLR_NAME(x)                                                                                                    \
  case x:                                                                                                              \
    return #x
    CLR_NAME(CL_SUCCESS);
    CLR_NAME(CL_DEVICE_NOT_FOUND);
    CLR_NAME(CL_DEVICE_NOT_AVAILABLE);
    CLR_NAME(CL_COMPILER_NOT_AVAILABLE);
    CLR_NAME(CL_MEM_OBJECT_ALLOCATION_FAILURE);
    CLR_NAME(CL_OUT_OF_RESOURCES);
    CLR_NAME(CL_OUT_OF_HOST_MEMORY);
    CLR_NAME(CL_PROFILING_INFO_NOT_AVAILABLE);
    CLR_NAME(CL_MEM_COPY_OVERLAP);
    CLR_NAME(CL_IMAGE_FORMAT_MISMATCH);
    CLR_NAME(CL_IMAGE_FORMAT_NOT_SUPPORTED);
    CLR_NAME(CL_BUILD_PROGRAM_FAILURE);
    CLR_NAME(CL_MAP_FAILURE);
    CLR_NAME(CL_MISALIGNED_SUB_BUFFER_OFFSET);
    CLR_NAME(CL_COMPILE_PROGRAM_FAILURE);
    CLR_NAME(CL_LINKER_NOT_AVAILABLE);
    CLR_NAME(CL_LINK_PROGRAM_FAILURE);
    CLR_NAME(CL_INVALID_VALUE);
    CLR_NAME(CL_INVALID_DEVICE_TYPE);
    CLR_NAME(CL_INVALID_PLATFORM);
    CLR_NAME(CL_INVALID_DEVICE);
    CLR_NAME(CL_INVALID_CONTEXT);
    CLR_NAME(CL_INVALID_QUEUE_PROPERTIES);
    CLR_NAME(CL_INVALID_COMMAND_QUEUE);
    CLR_NAME(CL_INVALID_HOST_PTR);
    CLR_NAME(CL_INVALID_MEM_OBJECT);
    CLR_NAME(CL_INVALID_IMAGE_FORMAT_DESCRIPTOR);
    CLR_NAME(CL_INVALID_IMAGE_SIZE);
    CLR_NAME(CL_INVALID_SAMPLER);
    CLR_NAME(CL_INVALID_BINARY);
    CLR_NAME(CL_INVALID_BUILD_OPTIONS);
    CLR_NAME(CL_INVALID_PROGRAM);
    CLR_NAME(CL_INVALID_PROGRAM_EXECUTABLE);
    CLR_NAME(CL_INVALID_KERNEL_NAME);
    CLR_NAME(CL_INVALID_KERNEL_DEFINITION);
    CLR_NAME(CL_INVALID_KERNEL);
    CLR_NAME(CL_INVALID_ARG_INDEX);
    CLR_NAME(CL_INVALID_ARG_VALUE);
    CLR_NAME(CL_INVALID_ARG_SIZE);
    CLR_NAME(CL_INVALID_KERNEL_ARGS);
    CLR_NAME(CL_INVALID_WORK_DIMENSION);
    CLR_NAME(CL_INVALID_WORK_GROUP_SIZE);
    CLR_NAME(CL_INVALID_WORK_ITEM_SIZE);
    CLR_NAME(CL_INVALID_GLOBAL_OFFSET);
    CLR_NAME(CL_INVALID_EVENT_WAIT_LIST);
    CLR_NAME(CL_INVALID_EVENT);
    CLR_NAME(CL_INVALID_OPERATION);
    CLR_NAME(CL_INVALID_GL_OBJECT);
    CLR_NAME(CL_INVALID_BUFFER_SIZE);
    CLR_NAME(CL_INVALID_MIP_LEVEL);
    CLR_NAME(CL_INVALID_GLOBAL_WORK_SIZE);
    CLR_NAME(CL_INVALID_PROPERTY);
#undef CLR_NAME
  default:
    return "CL_UNKNOWN_ERROR";
  }
}

namespace {
std::string message(int code, const std::string& call, const std::string& log) {
  std::string m = "OpenCL error " + std::string(cl_error_name(code)) + " (" + std::to_string(code) + ") in " + call;
  if (!log.empty())
    m += "; build log:\n" + log;
  return m;
}
} // namespace

ClError::ClError(int code, std::string call, std::string build_log)
    : DeviceError(message(code, call, build_log), code), call_(std::move(call)), build_log_(std::move(build_log)) {}

void throw_cl_error(int code, const std::string& call) {
  if (code == CL_MEM_OBJECT_ALLOCATION_FAILURE || code == CL_OUT_OF_RESOURCES || code == CL_OUT_OF_HOST_MEMORY)
    throw MemoryError("out of memory: " + message(code, call, "") +
                          "; lower the image size, samples or shadow-map resolution",
                      0, 0, code);
  throw ClError(code, call);
}

} // namespace clr
