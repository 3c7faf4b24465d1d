// One IntersectionObserver for every decflow element on the page: each registers a callback that
// hears whether it is (near) the viewport, so offscreen figures stop animating.
type Callback = (visible: boolean) => void;

const callbacks = new Map<Element, Callback>();
let observer: IntersectionObserver | undefined;

export function watchVisibility(el: Element, cb: Callback): () => void {
  observer ??= new IntersectionObserver(
    (entries) => {
      for (const e of entries) callbacks.get(e.target)?.(e.isIntersecting);
    },
    { rootMargin: '64px' },
  );
  callbacks.set(el, cb);
  observer.observe(el);
  return () => {
    callbacks.delete(el);
    observer?.unobserve(el);
  };
}
