// Copyright (c) 2026 The Mesh_backtracking project.
// All rights reserved.
//
// This file is part of the Mesh_backtracking package for CGAL.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s)     : The Mesh_backtracking developers

#ifndef CGAL_MESH_BACKTRACKING_INTERNAL_ELEMENT_SET_H
#define CGAL_MESH_BACKTRACKING_INTERNAL_ELEMENT_SET_H

#include <cstddef>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Mesh_backtracking {
namespace internal {

/*
  A set of elements given by their keys (non-zero 64-bit integers that the adaptor derives from
  the element: an address, or an index plus one), for the elements of one cavity: open addressing
  with linear probing, cleared in time proportional to its size. Each region grower has its own,
  so that regions can be grown concurrently on the same mesh without writing to it.
*/
class Element_set
{
public:
  Element_set() : m_table(64, 0), m_shift(64 - 6) {}

  bool contains(std::uint64_t key) const
  {
    for(std::size_t i = slot(key);; i = (i + 1) & (m_table.size() - 1)) {
      if(m_table[i] == key) return true;
      if(m_table[i] == 0) return false;
    }
  }

  // Inserts `key` (not in the set, not 0).
  void insert(std::uint64_t key)
  {
    if(2 * (m_used.size() + 1) > m_table.size()) rehash();
    place(key);
  }

  void clear()
  {
    for(std::size_t i : m_used) m_table[i] = 0;
    m_used.clear();
  }

private:
  // Fibonacci hashing (the low bits of an address are alignment, consecutive indices cluster).
  std::size_t slot(std::uint64_t key) const
  {
    return static_cast<std::size_t>((key * UINT64_C(0x9E3779B97F4A7C15)) >> m_shift);
  }

  void place(std::uint64_t key)
  {
    std::size_t i = slot(key);
    while(m_table[i] != 0) i = (i + 1) & (m_table.size() - 1);
    m_table[i] = key;
    m_used.push_back(i);
  }

  void rehash()
  {
    std::vector<std::uint64_t> items;
    items.reserve(m_used.size());
    for(std::size_t i : m_used) items.push_back(m_table[i]);
    m_table.assign(2 * m_table.size(), 0);
    --m_shift;
    m_used.clear();
    for(std::uint64_t k : items) place(k);
  }

  std::vector<std::uint64_t> m_table;
  std::vector<std::size_t> m_used;
  int m_shift;
};

// The key of a handle that points to its element (a TDS handle, a `Polyhedron_3` handle).
template <class Handle>
std::uint64_t address_key(const Handle& h)
{
  return static_cast<std::uint64_t>(reinterpret_cast<std::uintptr_t>(static_cast<const void*>(&*h)));
}

// A hash of element handles through their adaptor's keys, for the driver's sets.
template <class Adaptor>
struct Key_hash
{
  template <class Element>
  std::size_t operator()(const Element& e) const
  {
    return static_cast<std::size_t>(Adaptor::element_key(e) * UINT64_C(0x9E3779B97F4A7C15) >> 16);
  }
};

} // namespace internal
} // namespace Mesh_backtracking
} // namespace CGAL

#endif // CGAL_MESH_BACKTRACKING_INTERNAL_ELEMENT_SET_H
