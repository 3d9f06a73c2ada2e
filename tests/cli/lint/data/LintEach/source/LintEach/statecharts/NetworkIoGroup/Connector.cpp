#include "Connector.h"

#include <netdb.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

namespace NetworkIoGroup {

void Connector::onEnter() {
  int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(10000);
  int connected = ::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address);
  ::close(fd);
  out.setresult(connected);
  emit<Done>();
}

void Connector::onExit() {
  addrinfo* found = nullptr;
  if (::getaddrinfo("localhost", "80", nullptr, &found) == 0) ::freeaddrinfo(found);
}

}  // namespace NetworkIoGroup
