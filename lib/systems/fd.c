/* placeholder: being written */
typedef int hx_placeholder_fd;
