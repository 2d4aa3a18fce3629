// The agents of sim/agents.cc, for their allocators' files (sim/*_allocator.cc). Callers outside
// the simulator use dta::make_agent of sim/robot_api.h.
#pragma once

#include <memory>

#include "sim/robot_api.h"

namespace dta {

std::unique_ptr<RobotAgent> make_utility_agent(const AgentConfig& config);       // uf
std::unique_ptr<RobotAgent> make_random_agent(const AgentConfig& config);        // rs
std::unique_ptr<RobotAgent> make_contract_net_agent(const AgentConfig& config);  // cnp
std::unique_ptr<RobotAgent> make_knapsack_agent(const AgentConfig& config);      // ks
std::unique_ptr<RobotAgent> make_intent_agent(const AgentConfig& config);        // uf-intent

}  // namespace dta
