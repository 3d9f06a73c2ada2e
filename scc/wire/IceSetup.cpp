#include "scc/wire/IceSetup.h"

#include "scc/wire/RunSecret.h"

namespace scc::wire {

namespace {
Ice::InitializationData defaults(const std::string& locator) {
  Ice::InitializationData init;
  init.properties = Ice::createProperties();
  init.properties->setProperty("Ice.ACM.Close", "0");
  init.properties->setProperty("Ice.ACM.Heartbeat", "3");
  init.properties->setProperty("Ice.Default.Host", "127.0.0.1");
  init.properties->setProperty("Ice.Override.ConnectTimeout", "2000");
  // Entries of a restarted offerer must find its new endpoints, not a cached old one.
  init.properties->setProperty("Ice.Default.LocatorCacheTimeout", "0");
  init.properties->setProperty("Ice.ThreadPool.Client.SizeMax", "8");
  init.properties->setProperty("Ice.ThreadPool.Server.SizeMax", "16");
  init.properties->setProperty("Ice.Warn.Connections", "0");
  // Parameters are values a robot program passes around (point clouds, trajectories, images as
  // lists): Ice's default of 1 MiB per message is too small for them. 256 MiB, the same in
  // scc run and every offerer, so that what works in one process works over processes.
  init.properties->setProperty("Ice.MessageSizeMax", "262144");
  if (!locator.empty()) init.properties->setProperty("Ice.Default.Locator", locator);
  if (!runSecret().empty()) init.properties->setProperty("Ice.ImplicitContext", "Shared");
  return init;
}

// Every request of this process carries the run's secret (RunSecret.h).
std::shared_ptr<Ice::Communicator> withSecret(std::shared_ptr<Ice::Communicator> communicator) {
  std::string secret = runSecret();
  if (!secret.empty()) communicator->getImplicitContext()->put(kRunSecretContextKey, secret);
  return communicator;
}
}  // namespace

std::shared_ptr<Ice::Communicator> makeCommunicator(int& argc, char** argv,
                                                    const std::string& locator) {
  Ice::InitializationData init = defaults(locator);
  init.properties = Ice::createProperties(argc, argv, init.properties);
  return withSecret(Ice::initialize(argc, argv, init));
}

std::shared_ptr<Ice::Communicator> makeCommunicator(const std::string& locator) {
  return withSecret(Ice::initialize(defaults(locator)));
}

std::shared_ptr<Ice::Communicator> makeCommunicator(const std::string& configFile,
                                                    const std::string& locator) {
  Ice::InitializationData init = defaults({});
  if (!configFile.empty()) init.properties->load(configFile);
  if (!locator.empty()) init.properties->setProperty("Ice.Default.Locator", locator);
  return withSecret(Ice::initialize(init));
}

std::string offererName(const std::string& group) {
  return group + "RemoteStateOfferer";
}
std::string offererProxy(const std::string& group) {
  return offererName(group) + "@" + offererName(group);
}

}  // namespace scc::wire
