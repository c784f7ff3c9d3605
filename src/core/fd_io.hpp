#pragma once
// Whole-buffer reads and writes on file descriptors (pipes and sockets
// between worker processes and their parent).
#include <cstddef>

namespace quadevo {

// False on EOF or error. `socket`: fd is a socket, written with MSG_NOSIGNAL,
// so that a dead reader is an error (EPIPE) here instead of a SIGPIPE that
// ends the whole process.
bool write_all(int fd, const void* data, std::size_t n, bool socket = false);
bool read_all(int fd, void* data, std::size_t n);

}  // namespace quadevo
