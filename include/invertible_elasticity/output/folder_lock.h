#ifndef invertible_elasticity_output_folder_lock_h
#define invertible_elasticity_output_folder_lock_h

#include <string>

namespace InvertibleElasticity
{
  namespace Output
  {
    /**
     * An exclusive lock on a results folder: the advisory lock (flock) of
     * the file FOLDER.lock, held while a run writes FOLDER.partial and
     * publishes FOLDER, so that a second run into the same Output folder is
     * refused instead of interleaving its rows with the first one's. The
     * kernel drops the lock when its process ends, however it ends: the
     * file a killed run leaves behind is taken over by the next run. The
     * lock file is removed when the lock is released normally.
     */
    class FolderLock
    {
    public:
      FolderLock() = default;
      ~FolderLock();
      FolderLock(const FolderLock &) = delete;
      FolderLock &
      operator=(const FolderLock &) = delete;

      /// Take the lock of @p folder; an empty string on success, else why
      /// not ("another run (process 1234) is writing into 'results' ...").
      std::string
      acquire(const std::string &folder);

      /// Whether this object holds a lock.
      bool
      held() const
      {
        return descriptor >= 0;
      }

      /// Give the lock up and remove the lock file (also the destructor).
      void
      release();

    private:
      int         descriptor = -1;
      std::string path;
    };
  } // namespace Output
} // namespace InvertibleElasticity

#endif
