// Conditions over Ice (wire/IceConditions.h), both ends in this process on two
// communicators: the handler's side with a real ConditionHandler and observer, the installing
// side as an offerer has it. End to end with scc run and an offerer: SimOverIceTest.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "scc/runtime/observers/LocalConditionHandler.h"
#include "scc/wire/IceConditions.h"
#include "scc/wire/IceSetup.h"

namespace scc {
namespace {

using namespace std::chrono_literals;
using runtime::Value;

template <typename F>
bool eventually(F done) {
  for (int i = 0; i < 2000; ++i) {
    if (done()) return true;
    std::this_thread::sleep_for(1ms);
  }
  return done();
}

runtime::ConditionSpec spec(const std::string& expression) {
  auto term = model::parseConditionTerm(expression);
  if (!term) throw std::runtime_error(term.error().message);
  return runtime::ConditionSpec{0, expression, std::move(*term)};
}

class IceConditions : public ::testing::Test {
 protected:
  IceConditions() {
    observer = std::make_shared<runtime::ObserverBase>("ForceTorqueObserver");
    force = observer->declare("forces", "TCP R", Value(0.0));
    handler.addObserver(observer);
    server = wire::makeCommunicator();
    auto serverAdapter = server->createObjectAdapterWithEndpoints("", "tcp -h 127.0.0.1 -p 0");
    auto proxy = serverAdapter->add(wire::makeConditionHandlerServant(handler),
                                    Ice::stringToIdentity(wire::kConditionHandlerIdentity));
    serverAdapter->activate();
    client = wire::makeCommunicator();
    clientAdapter = client->createObjectAdapterWithEndpoints("", "tcp -h 127.0.0.1 -p 0");
    service = std::make_unique<wire::RemoteConditionService>(client, clientAdapter,
                                                             server->proxyToString(proxy));
    clientAdapter->activate();
  }
  ~IceConditions() override {
    service.reset();
    client->destroy();
    server->destroy();
  }
  void push(double newtons) {
    observer->set(force, Value(newtons));
    observer->publish();
  }

  std::shared_ptr<runtime::ObserverBase> observer;
  std::uint32_t force = 0;
  runtime::LocalConditionHandler handler;
  std::shared_ptr<Ice::Communicator> server, client;
  std::shared_ptr<Ice::ObjectAdapter> clientAdapter;
  std::unique_ptr<wire::RemoteConditionService> service;
  std::atomic<int> fired{0};
  // The installing state: its parameter `limit` is what the term's $limit names.
  runtime::ConditionOwner owner{"Top/Guard", [](std::string_view name) -> std::optional<Value> {
                                  if (name == "limit") return Value(5.0);
                                  return std::nullopt;
                                }};
};

TEST_F(IceConditions, AConditionFiresIntoTheInstallingProcessAndGoesWhenRemoved) {
  std::string error;
  std::uint64_t id = service->install(
      spec("ForceTorqueObserver.forces.\"TCP R\" larger($limit)"), owner, [&] { ++fired; }, error);
  ASSERT_NE(id, 0U) << error;
  EXPECT_EQ(handler.active(), 1U);
  push(4.0);  // under the state's limit of 5
  std::this_thread::sleep_for(20ms);
  EXPECT_EQ(fired.load(), 0);
  push(6.0);
  ASSERT_TRUE(eventually([&] { return fired.load() == 1; })) << "the firing did not arrive";
  ASSERT_EQ(handler.history().size(), 1U);
  EXPECT_EQ(handler.history()[0].state, "Top/Guard");
  service->remove(id);
  EXPECT_TRUE(eventually([&] { return handler.active() == 0; }));
  push(0.0);
  push(7.0);
  std::this_thread::sleep_for(20ms);
  EXPECT_EQ(fired.load(), 1) << "a removed condition fired";
}

TEST_F(IceConditions, ARefusedConditionSaysWhyInTheInstallingProcess) {
  std::string error;
  EXPECT_EQ(service->install(spec("NoSuchObserver.forces.x larger(1)"), owner, [] {}, error), 0U);
  EXPECT_NE(error.find("NoSuchObserver"), std::string::npos) << error;
  error.clear();
  EXPECT_EQ(service->install(
                spec("ForceTorqueObserver.forces.\"TCP R\" larger($missing)"), owner, [] {}, error),
            0U);
  EXPECT_NE(error.find("$missing"), std::string::npos) << error;
  EXPECT_EQ(handler.active(), 0U);
}

// The offerer crashed (its adapter, and with it the listener, is gone) without removing: the
// next firing finds nobody and the handler drops the condition, rather than evaluating a dead
// state's literals for the rest of the run.
TEST_F(IceConditions, AConditionWhoseInstallerIsGoneIsDroppedAtItsNextFiring) {
  std::string error;
  ASSERT_NE(
      service->install(
          spec("ForceTorqueObserver.forces.\"TCP R\" larger(5)"), owner, [&] { ++fired; }, error),
      0U)
      << error;
  clientAdapter->destroy();
  EXPECT_EQ(handler.active(), 1U);
  push(6.0);
  EXPECT_TRUE(eventually([&] { return handler.active() == 0; }))
      << "the condition of a gone installer stayed";
  EXPECT_EQ(fired.load(), 0);
}

TEST(IceConditionsLookup, WithoutAHandlerInstallingFailsSayingWhy) {
  auto client = wire::makeCommunicator();
  auto adapter = client->createObjectAdapterWithEndpoints("", "tcp -h 127.0.0.1 -p 0");
  // No locator: the well-known object cannot be found.
  wire::RemoteConditionService service(client, adapter);
  std::string error;
  EXPECT_EQ(service.install(spec("ForceTorqueObserver.forces.x larger(1)"), {}, [] {}, error), 0U);
  EXPECT_NE(error.find("no process serves conditions"), std::string::npos) << error;
  client->destroy();
}

}  // namespace
}  // namespace scc
