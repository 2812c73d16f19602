// Copyright (c) 2026 The ARAP project.
// SPDX-License-Identifier: LGPL-3.0-or-later

// The overlay of the rigidity errors (doc/studio.md, `overlay`): each page turns it on or off for
// itself; the deformation thread computes the errors only while some page has it on, so that a drag
// costs what it did without it.
#include "studio.h"

#include <algorithm>

namespace arap_studio {

void Studio::set_overlay(Page& page, const Request& r)
{
  page.rigidity = r.rigidity;
  page.rigidity_due = false;
  if(page.rigidity && m_rigidity_posted && m_rigidity && m_rigidity->size() == m_mesh->vertices())
  {
    // The worker computes already: this page gets the newest errors now, and the later ones.
    page.rigidity_due = true;
    if(page.wake)
      page.wake();
    return;
  }
  post_overlay();
}

void Studio::post_overlay()
{
  const bool any = std::any_of(m_pages.begin(), m_pages.end(), [](const auto& p) { return p->rigidity; });
  if(any == m_rigidity_posted)
    return;
  m_rigidity_posted = any;
  if(!any)
    m_rigidity.reset();
  m_worker.post_overlay(any);
}

void Studio::take_rigidity(const Publication& p)
{
  // Errors of another mesh (published before a load's mesh reached this thread) are dropped.
  if(!m_rigidity_posted || p.rigidity->size() != m_mesh->vertices())
    return;
  m_rigidity = p.rigidity;
  m_rigidity_update = p.update;
  for(const std::shared_ptr<Page>& page : m_pages)
    if(page->greeted && page->rigidity)
    {
      page->rigidity_due = true;
      if(page->wake)
        page->wake();
    }
}

std::optional<Outgoing> Studio::rigidity_frame(Page& page)
{
  if(!page.rigidity_due)
    return std::nullopt;
  page.rigidity_due = false;
  if(!page.rigidity || !m_rigidity || m_rigidity->size() != m_mesh->vertices())
    return std::nullopt;
  return Outgoing{true, encode_rigidity(m_rigidity_update, *m_rigidity)};
}

} // namespace arap_studio
