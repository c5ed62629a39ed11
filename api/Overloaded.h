#pragma once
// std::visit over the scene's variants (Light, Shape) with one lambda per
// alternative: a light or shape added to the variant and not handled at a
// visit is a compile error, where a chain of get_if would fall through.
namespace phongd {

template <class... Handlers>
struct Overloaded : Handlers... {
    using Handlers::operator()...;
};
template <class... Handlers>
Overloaded(Handlers...) -> Overloaded<Handlers...>;

}  // namespace phongd
