#pragma once
// A mission is a DAG of tasks (conjunctive arcs = precedence) plus the scenario it acts on.
#include <demir/core/id_index.hpp>
#include <demir/mission/scenario.hpp>
#include <demir/mission/task.hpp>

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

namespace demir {

class DEMIR_API Mission {
 public:
  std::string name;
  std::string description;
  Scenario scenario;
  std::string source_file;

  // Adds a task; ids must be unique (checked by validate()).
  void add(Task task);
  [[nodiscard]] const std::vector<Task>& tasks() const { return tasks_; }
  [[nodiscard]] std::vector<Task>& tasks() { return tasks_; }
  [[nodiscard]] std::size_t size() const { return tasks_.size(); }

  // Dense index of a task id, or -1. Rebuilt by index().
  [[nodiscard]] int find(std::string_view id) const { return by_id_.find(id); }
  // Rebuilds the id index and the predecessor/successor lists; call after editing tasks.
  // Throws InputErrors for duplicate ids, unknown dependencies and cycles (the cycle printed).
  void index();

  // Direct predecessors and successors by dense index (valid after index()).
  [[nodiscard]] const std::vector<std::vector<int>>& predecessors() const { return preds_; }
  [[nodiscard]] const std::vector<std::vector<int>>& successors() const { return succs_; }
  // One topological order of all tasks (Kahn, ties by declaration order).
  [[nodiscard]] const std::vector<int>& topological_order() const { return topo_; }

 private:
  std::vector<Task> tasks_;
  IdIndex by_id_;
  std::vector<std::vector<int>> preds_, succs_;
  std::vector<int> topo_;
};

}  // namespace demir
